/**
 * A problem with a model file that the user must be told about. `problem` says what is
 * wrong ("it has no faces"); the loader adds the file name to make the message.
 */
export class ModelLoadProblem extends Error {
  constructor(readonly problem: string) {
    super(problem);
    this.name = 'ModelLoadProblem';
  }
}

/** The loading of this model was cancelled by a newer one. Not shown to the user. */
export class LoadCancelled extends Error {
  constructor() {
    super('cancelled by a newer model');
    this.name = 'LoadCancelled';
  }
}

export function loadErrorMessage(fileName: string, problem: string): string {
  return `Could not load "${fileName}": ${problem}.`.replace(/\.\.$/, '.');
}
