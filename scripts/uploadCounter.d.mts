/** Types of uploadCounter.mjs, for the tests. */
export interface UploadCall {
  kind: 'bufferData' | 'bufferSubData';
  target: number;
  bytes: number;
}
export interface Uploads {
  calls: UploadCall[];
  created: number;
  deleted: number;
}
export function countUploads(): void;
export const ARRAY_BUFFER: number;
export const ELEMENT_ARRAY_BUFFER: number;
