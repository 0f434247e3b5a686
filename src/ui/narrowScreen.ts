/**
 * Below 640 px wide (a phone, a narrow iframe) the control panel, the equations and the
 * pixel probe would cover each other and most of the model: there, opening one closes the
 * others. Wider screens have room for all three side by side.
 */
export const NARROW_SCREEN = '(max-width: 639px)';

export interface Sheet {
  /** Calls back whenever the sheet opens. */
  onOpen(listener: () => void): void;
  close(): void;
}

export class OneSheetAtATime {
  private readonly sheets: Sheet[] = [];
  private readonly narrow = window.matchMedia(NARROW_SCREEN);

  add(sheet: Sheet): void {
    this.sheets.push(sheet);
    sheet.onOpen(() => {
      if (!this.narrow.matches) return;
      for (const other of this.sheets) if (other !== sheet) other.close();
    });
  }

  get isNarrow(): boolean {
    return this.narrow.matches;
  }
}
