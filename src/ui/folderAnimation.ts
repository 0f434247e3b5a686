/**
 * lil-gui animates a folder opening and closing, and tidies up on `transitionend`. When that
 * event never comes (the browser drew no frame between the start and the target height, or
 * the transition was cancelled), the folder stays at a fixed height with pointer-events off:
 * its controls cannot be clicked. This ends every animation by time too, and skips it for
 * those who asked for reduced motion.
 */
import type GUI from 'lil-gui';

/** lil-gui's own transition-duration for `.lil-children` (300ms), with a margin. */
const ANIMATION_END_MS = 450;

const settled = new WeakSet<GUI>();

export function settleFolderAnimations(gui: GUI): void {
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  for (const folder of [gui, ...gui.foldersRecursive()]) {
    if (settled.has(folder)) continue;
    settled.add(folder);
    const animated = folder.openAnimated.bind(folder);
    folder.openAnimated = (open = true) => {
      if (reducedMotion.matches) return folder.open(open);
      animated(open);
      window.setTimeout(() => endAnimation(folder), ANIMATION_END_MS);
      return folder;
    };
  }
}

function endAnimation(folder: GUI): void {
  if (!folder.domElement.classList.contains('lil-transition')) return;
  folder.$children.style.height = '';
  folder.domElement.classList.remove('lil-transition');
}
