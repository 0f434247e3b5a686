/** The mesh a format's reader returns to parseModel, and helpers the readers share. */

export interface RawMesh {
  positions: Float32Array;
  /** null: a triangle soup, every 3 vertices one triangle. */
  indices: Uint32Array | null;
  meshCount: number;
  /** Which of the given sibling files were read (a .gltf's buffers). */
  usedSiblings?: Set<File>;
}

/** The array itself when it is already a Float32Array (three's loaders mostly give one). */
export function toFloat32(array: ArrayLike<number>): Float32Array {
  return array instanceof Float32Array ? array : Float32Array.from(array);
}

export function toUint32(array: ArrayLike<number>): Uint32Array {
  return array instanceof Uint32Array ? array : Uint32Array.from(array);
}

export function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** "a", "a" and "b", "a", "b" and 3 more. */
export function listNames(names: string[]): string {
  const quoted = names.map((n) => `"${n}"`);
  if (quoted.length <= 1) return quoted.join('');
  if (quoted.length <= 3) return `${quoted.slice(0, -1).join(', ')} and ${quoted[quoted.length - 1]}`;
  return `${quoted.slice(0, 2).join(', ')} and ${quoted.length - 2} more`;
}
