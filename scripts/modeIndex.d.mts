/** Types of modeIndex.mjs, for the Vite plugin (scripts/vite/modeIndex.ts) and the unit test. */
export const FOLDER_LIST: string;
export function modeFolders(root?: string): string[];
export function constantOf(folder: string): string;
export function modeIndexFiles(root?: string): Promise<{ file: string; text: string }[]>;
export function updateModeIndex(root?: string, mode?: 'write' | 'check'): Promise<{ stale: string[]; written: string[] }>;
