/**
 * PNG text metadata: writes and reads tEXt (Latin-1) and iTXt (UTF-8, uncompressed)
 * chunks in an encoded PNG, CRC32 included (PNG spec, 3rd ed., sections 5 and 11.3.3).
 * Works on bytes only, so it runs in the page and in Node tests alike.
 */

export interface PngText {
  keyword: string;
  text: string;
}

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/** CRC-32 as PNG (and zlib, gzip) define it: polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF. */
export function crc32(bytes: Uint8Array, crc = 0xffffffff): number {
  for (let i = 0; i < bytes.length; i++) crc = CRC_TABLE[(crc ^ bytes[i]) & 0xff] ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}

interface RawChunk {
  type: string;
  /** Offset of the chunk's length field in the file. */
  offset: number;
  data: Uint8Array;
}

/** The chunks of a PNG, in order; throws on a bad signature, a truncated chunk or a CRC mismatch. */
function readChunks(png: Uint8Array): RawChunk[] {
  if (png.length < 8 || SIGNATURE.some((b, i) => png[i] !== b)) throw new Error('not a PNG file (bad signature)');
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  const chunks: RawChunk[] = [];
  let offset = 8;
  while (offset < png.length) {
    if (offset + 12 > png.length) throw new Error(`truncated PNG: a chunk header at byte ${offset} runs past the end`);
    const length = view.getUint32(offset);
    const type = String.fromCharCode(...png.subarray(offset + 4, offset + 8));
    const end = offset + 12 + length;
    if (end > png.length) throw new Error(`truncated PNG: chunk ${type} at byte ${offset} declares ${length} bytes, past the end`);
    const stored = view.getUint32(offset + 8 + length);
    if (crc32(png.subarray(offset + 4, offset + 8 + length)) !== stored)
      throw new Error(`PNG chunk ${type} at byte ${offset} has a wrong CRC`);
    chunks.push({ type, offset, data: png.subarray(offset + 8, offset + 8 + length) });
    offset = end;
    if (type === 'IEND') break;
  }
  if (chunks[0]?.type !== 'IHDR') throw new Error('PNG does not start with IHDR');
  if (chunks[chunks.length - 1].type !== 'IEND') throw new Error('truncated PNG: no IEND chunk');
  return chunks;
}

/** One chunk, length + type + data + CRC. */
export function encodeChunk(type: string, data: Uint8Array): Uint8Array {
  if (!/^[A-Za-z]{4}$/.test(type)) throw new Error(`PNG chunk type must be four ASCII letters, got "${type}"`);
  const chunk = new Uint8Array(12 + data.length);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) chunk[4 + i] = type.charCodeAt(i);
  chunk.set(data, 8);
  view.setUint32(8 + data.length, crc32(chunk.subarray(4, 8 + data.length)));
  return chunk;
}

/** Keywords: 1-79 printable Latin-1 characters, no leading, trailing or double spaces. */
function checkKeyword(keyword: string): void {
  if (keyword.length < 1 || keyword.length > 79) throw new Error(`PNG text keyword must have 1 to 79 characters, got ${keyword.length}`);
  if (!/^[\x20-\x7e\xa1-\xff]+$/.test(keyword) || /^ | $| {2}/.test(keyword))
    throw new Error(`PNG text keyword "${keyword}" has characters PNG does not allow`);
}

/** tEXt where the text is Latin-1 (no NUL), else iTXt with UTF-8. */
export function encodeTextChunk({ keyword, text }: PngText): Uint8Array {
  checkKeyword(keyword);
  const key = latin1Bytes(keyword);
  // eslint-disable-next-line no-control-regex -- Latin-1 without NUL is what tEXt allows
  if (/^[\x01-\xff]*$/.test(text)) {
    const data = new Uint8Array(key.length + 1 + text.length);
    data.set(key, 0);
    data.set(latin1Bytes(text), key.length + 1);
    return encodeChunk('tEXt', data);
  }
  // iTXt: keyword NUL, compression flag 0, method 0, empty language tag NUL, empty translated keyword NUL, UTF-8 text
  const utf8 = new TextEncoder().encode(text);
  const data = new Uint8Array(key.length + 5 + utf8.length);
  data.set(key, 0);
  data.set(utf8, key.length + 5);
  return encodeChunk('iTXt', data);
}

/** A copy of the PNG with the entries as text chunks right after IHDR (readers see them before the image data). */
export function insertTextChunks(png: Uint8Array, entries: PngText[]): Uint8Array<ArrayBuffer> {
  const chunks = readChunks(png);
  const afterHeader = chunks[1].offset;
  const encoded = entries.map(encodeTextChunk);
  const out = new Uint8Array(png.length + encoded.reduce((n, c) => n + c.length, 0));
  out.set(png.subarray(0, afterHeader), 0);
  let at = afterHeader;
  for (const chunk of encoded) {
    out.set(chunk, at);
    at += chunk.length;
  }
  out.set(png.subarray(afterHeader), at);
  return out;
}

/**
 * Every tEXt and uncompressed iTXt entry, in file order. Compressed iTXt and zTXt need
 * zlib and are reported with a note instead of their text.
 */
export function readTextChunks(png: Uint8Array): PngText[] {
  const entries: PngText[] = [];
  for (const { type, data } of readChunks(png)) {
    if (type !== 'tEXt' && type !== 'iTXt' && type !== 'zTXt') continue;
    const nul = data.indexOf(0);
    if (nul < 1) throw new Error(`PNG ${type} chunk without a keyword`);
    const keyword = latin1String(data.subarray(0, nul));
    if (type === 'tEXt') {
      entries.push({ keyword, text: latin1String(data.subarray(nul + 1)) });
    } else if (type === 'zTXt') {
      entries.push({ keyword, text: '(zTXt: compressed, not read)' });
    } else {
      const compressed = data[nul + 1] === 1;
      const languageEnd = data.indexOf(0, nul + 3);
      const translatedEnd = languageEnd < 0 ? -1 : data.indexOf(0, languageEnd + 1);
      if (translatedEnd < 0) throw new Error(`PNG iTXt chunk "${keyword}" is malformed`);
      const text = data.subarray(translatedEnd + 1);
      entries.push({ keyword, text: compressed ? '(iTXt: compressed, not read)' : new TextDecoder('utf-8', { fatal: true }).decode(text) });
    }
  }
  return entries;
}

function latin1Bytes(text: string): Uint8Array {
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

function latin1String(bytes: Uint8Array): string {
  let text = '';
  for (let i = 0; i < bytes.length; i++) text += String.fromCharCode(bytes[i]);
  return text;
}
