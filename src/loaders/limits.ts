/**
 * Size limits for models from outside. They are checked before the expensive work: the
 * file size before reading, the triangle count from the file's header (PLY, binary STL,
 * glTF accessors, OBJ face lines) before parsing.
 *
 * Why these numbers: preparing a mesh peaks at about 150-250 bytes per input triangle in
 * the Worker (file bytes, the loader's arrays, welding, adjacency, two normal fields) plus
 * the copy on the main thread and on the GPU; 4 million triangles is then about 1 GB, which
 * a desktop browser tab can hold. Text formats need ~2 bytes of string per byte of file,
 * and V8 strings stop at ~512 M characters, so files are limited to 256 MiB.
 */
export const MAX_FILE_BYTES = 256 * 1024 * 1024;
export const MAX_TRIANGLES = 4_000_000;

export function formatBytes(bytes: number): string {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KB`;
  if (bytes < 1024 * 1024 * 1024) return `${(bytes / (1024 * 1024)).toFixed(1)} MB`;
  return `${(bytes / (1024 * 1024 * 1024)).toFixed(2)} GB`;
}

export function formatCount(count: number): string {
  return count.toLocaleString('en-US');
}

/** The refusal for a file above MAX_FILE_BYTES, or null. */
export function fileSizeProblem(bytes: number): string | null {
  if (bytes > MAX_FILE_BYTES) {
    return `the file is ${formatBytes(bytes)}, above the limit of ${formatBytes(MAX_FILE_BYTES)} per model`;
  }
  return null;
}

/** The refusal for a triangle count above MAX_TRIANGLES, or null. */
export function triangleCountProblem(triangles: number, what = 'the file has'): string | null {
  if (triangles > MAX_TRIANGLES) {
    return `${what} ${formatCount(triangles)} triangles, above the limit of ${formatCount(MAX_TRIANGLES)} triangles per model`;
  }
  return null;
}
