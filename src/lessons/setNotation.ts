/** A lesson text with inline maths (inlineNotation.ts) as text nodes and <sub>/<sup> elements: never markup. */
import { inlineNotation } from './inlineNotation.ts';

export function setNotation(element: HTMLElement, text: string): void {
  element.replaceChildren(
    ...inlineNotation(text).map((segment) => {
      if (typeof segment === 'string') return document.createTextNode(segment);
      const script = document.createElement('sub' in segment ? 'sub' : 'sup');
      script.textContent = 'sub' in segment ? segment.sub : segment.sup;
      return script;
    }),
  );
}
