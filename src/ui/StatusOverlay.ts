/** Progress bar and messages in the page (never alert()). Text only: no markup from input. */
import { closeButton } from './closeButton.ts';
import type { MessageTopic } from '../app/messageTopic.ts';

/** Longest run without spaces a message shows whole (a pasted 100 KB URL is cut in its middle). */
const MAX_WORD = 160;

export function shortenLongWords(text: string): string {
  return text.replace(
    new RegExp(`\\S{${MAX_WORD + 1},}`, 'g'),
    (word) => `${word.slice(0, MAX_WORD / 2)}…(${word.length - MAX_WORD} characters)…${word.slice(-MAX_WORD / 2)}`,
  );
}

export class StatusOverlay {
  private readonly progress = document.createElement('div');
  private readonly progressBar = document.createElement('progress');
  private readonly progressLabel = document.createElement('span');
  private readonly messages = document.createElement('div');
  /** When each message about a topic was shown (performance.now()). */
  private readonly shownAt = new WeakMap<Element, number>();

  constructor(parent: HTMLElement) {
    this.progress.className = 'status-progress';
    this.progress.hidden = true;
    this.progressBar.max = 1;
    this.progress.append(this.progressLabel, this.progressBar);
    this.messages.className = 'status-messages';
    this.messages.setAttribute('role', 'alert');
    parent.append(this.progress, this.messages);
  }

  /**
   * The bar joins the overlays' bottom bar (legend, model status), whose place the panel
   * and the left stack already leave free: at the top it would cover the panel and the
   * gear in a narrow frame. Until the UI is there, it stays at the top of the canvas.
   */
  dockProgressIn(bottomBar: HTMLElement): void {
    this.progress.classList.add('status-progress--docked');
    bottomBar.append(this.progress);
  }

  setProgress(label: string, fraction: number | null): void {
    this.progress.hidden = fraction === null;
    if (fraction === null) return;
    this.progressLabel.textContent = label;
    this.progressBar.value = fraction;
  }

  /** A passing confirmation (not a problem): fades after a few seconds; a lasting one stays until dismissed. */
  showNotice(text: string, lasting = false): void {
    const notice = document.createElement('div');
    notice.className = 'status-notice';
    notice.textContent = shortenLongWords(text);
    this.messages.append(notice);
    if (lasting) notice.append(closeButton('dismiss', () => notice.remove()));
    else window.setTimeout(() => notice.remove(), 4000);
  }

  /** A problem; with a topic, a later success of that topic clears it (see resolved). */
  showError(text: string, topic?: MessageTopic): void {
    const message = document.createElement('div');
    message.className = 'status-message';
    message.textContent = shortenLongWords(text);
    if (topic) {
      message.dataset.topic = topic;
      this.shownAt.set(message, performance.now());
    }
    message.append(closeButton('dismiss', () => message.remove()));
    this.messages.append(message);
    while (this.messages.childElementCount > 4) this.messages.firstElementChild?.remove();
  }

  /** Work of the topic that started at `startedAt` (performance.now()) succeeded: older messages about it are no longer true. */
  resolved(topic: MessageTopic, startedAt: number): void {
    for (const message of [...this.messages.querySelectorAll<HTMLElement>('.status-message')]) {
      if (message.dataset.topic === topic && (this.shownAt.get(message) ?? Infinity) < startedAt) message.remove();
    }
  }
}
