/**
 * Several files given together (dropped or picked at once): which one is the model, and
 * which given file a glTF's relative buffer URI ("foo.bin", "buffers/foo%20a.bin") means.
 * Dropped files carry no folder, so a URI is matched by its last path segment, exactly
 * first and then ignoring case (files copied between systems change case).
 */
import { ACCEPTED_EXTENSIONS, extensionOf } from './detectFormat.ts';

/**
 * The model among several files: a .gltf first (its .bin and textures come along), then a
 * .glb, then the first file with a model extension, else the first file (its content decides).
 */
export function chooseModelFile<F extends { name: string }>(files: readonly F[]): { model: F; siblings: F[] } | null {
  if (files.length === 0) return null;
  const byExtension = (extension: string) => files.find((f) => extensionOf(f.name) === extension);
  const model =
    byExtension('gltf') ?? byExtension('glb') ?? files.find((f) => ACCEPTED_EXTENSIONS.includes(`.${extensionOf(f.name)}`)) ?? files[0];
  return { model, siblings: files.filter((f) => f !== model) };
}

/** The given file a relative URI refers to, or null. */
export function findSibling<F extends { name: string }>(uri: string, files: readonly F[]): F | null {
  const name = uriFileName(uri);
  return files.find((f) => f.name === name) ?? files.find((f) => f.name.toLowerCase() === name.toLowerCase()) ?? null;
}

/** The file name a relative URI ends in, decoded: "buffers/a%20b.bin" is "a b.bin". */
export function uriFileName(uri: string): string {
  const path = uri.split(/[?#]/)[0];
  const segment = path.split(/[\\/]/).pop() ?? path;
  try {
    return decodeURIComponent(segment);
  } catch {
    return segment; // a stray "%": take it literally
  }
}
