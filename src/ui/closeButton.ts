/** The × button of the page's overlays: a real button, named for screen readers. */
export function closeButton(accessibleName: string, onClose: () => void): HTMLButtonElement {
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = '×';
  button.setAttribute('aria-label', accessibleName);
  button.addEventListener('click', onClose);
  return button;
}
