/**
 * The styles' part of the fragment stage, written from their declarations
 * (src/modes/<style>/mode.ts): an #if chain over STYLE_<STYLE> that includes the style's
 * chunks and names its colour, shadeStyle = shade<Style>. chunks/shadeSurface.glsl includes
 * it as "styleChunks", so adding a style needs no edit there. A chain rather than the one
 * style's includes, so that the GPU test kernel (shaders/tests/fragment.glsl), compiled
 * with its defines written before it, gets the same code as the app.
 */
import { STYLES } from '../modes/index.ts';
import type { StyleDeclaration } from '../modes/modeDeclaration.ts';

/** The include name chunks/shadeSurface.glsl reads the chain under. */
export const STYLE_CHUNKS_INCLUDE = 'styleChunks';

/** The style's #define: STYLE_MY_STYLE for my-style. */
export function styleDefine(style: string): string {
  return `STYLE_${style.toUpperCase().replaceAll('-', '_')}`;
}

/** The GLSL function of the style's colour, defined by one of its chunks: shadeMyStyle for my-style. */
export function styleFunction(style: string): string {
  return `shade${style.replace(/(^|-)([a-z])/g, (_, __: string, letter: string) => letter.toUpperCase())}`;
}

export function styleChunkChain(styles: readonly StyleDeclaration[] = STYLES): string {
  const branches = styles.map(
    (style, i) =>
      `#${i === 0 ? 'if' : 'elif'} defined(${styleDefine(style.style)})\n` +
      style.chunks.map((chunk) => `#include "chunks/${chunk}"\n`).join('') +
      `#define shadeStyle ${styleFunction(style.style)}\n`,
  );
  // no style: the depth-gradient pass, which shades nothing
  return `${branches.join('')}#else\n#define shadeStyle(surface, inputs)\n#endif\n`;
}
