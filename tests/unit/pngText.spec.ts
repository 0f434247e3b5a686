/** PNG text chunks: CRC32, writing, reading back, and what other decoders make of the result. */

import { test, expect } from '@playwright/test';
import { PNG } from 'pngjs';
import { crc32, encodeChunk, insertTextChunks, readTextChunks } from '../../src/export/pngText.ts';

/** A small PNG made by pngjs, with a known pixel pattern. */
function samplePng(): Uint8Array {
  const png = new PNG({ width: 3, height: 2 });
  for (let i = 0; i < png.data.length; i++) png.data[i] = (i * 37) & 0xff;
  return new Uint8Array(PNG.sync.write(png));
}

function chunkTypes(png: Uint8Array): string[] {
  const types: string[] = [];
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  for (let offset = 8; offset < png.length; offset += 12 + view.getUint32(offset))
    types.push(String.fromCharCode(...png.subarray(offset + 4, offset + 8)));
  return types;
}

test('CRC-32 matches the standard check values', () => {
  const ascii = (s: string) => new TextEncoder().encode(s);
  expect(crc32(ascii('123456789'))).toBe(0xcbf43926); // the catalogue check value of CRC-32/ISO-HDLC
  expect(crc32(new Uint8Array(0))).toBe(0);
  // the IEND chunk every PNG ends with has the CRC AE 42 60 82
  expect(crc32(ascii('IEND'))).toBe(0xae426082);
  expect(Array.from(encodeChunk('IEND', new Uint8Array(0)))).toEqual([0, 0, 0, 0, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82]);
});

test('text entries round-trip, tEXt for Latin-1 and iTXt for the rest, after IHDR', () => {
  const entries = [
    { keyword: 'Software', text: 'Geometry-based shading' },
    { keyword: 'Description', text: 'σ 2, λ 0.5 — enhanced' },
    { keyword: 'Permalink query', text: 'mode=toon&sigma=3&v=1' },
    { keyword: 'Settings', text: JSON.stringify({ a: 1, b: 'x"y', c: [true, null] }) },
    { keyword: 'Empty', text: '' },
    { keyword: 'Latin', text: 'café, 2×3\nsecond line' },
  ];
  const original = samplePng();
  const tagged = insertTextChunks(original, entries);
  expect(readTextChunks(tagged)).toEqual(entries);
  expect(chunkTypes(tagged)).toEqual(['IHDR', 'tEXt', 'iTXt', 'tEXt', 'tEXt', 'tEXt', 'tEXt', ...chunkTypes(original).slice(1)]);
  // the image is untouched, and pngjs (which checks every CRC) still decodes it
  const a = PNG.sync.read(Buffer.from(original));
  const b = PNG.sync.read(Buffer.from(tagged));
  expect([b.width, b.height]).toEqual([3, 2]);
  expect(Buffer.compare(a.data, b.data)).toBe(0);
  expect(readTextChunks(original)).toEqual([]);
});

test('bad keywords are refused', () => {
  const png = samplePng();
  for (const keyword of ['', 'x'.repeat(80), ' lead', 'trail ', 'two  spaces', 'nul\0', 'ü'.normalize('NFD'), 'λ']) {
    expect(() => insertTextChunks(png, [{ keyword, text: 't' }]), JSON.stringify(keyword)).toThrow(/keyword/);
  }
  expect(() => insertTextChunks(png, [{ keyword: 'x'.repeat(79), text: 't' }])).not.toThrow();
});

test('corrupt or truncated files are reported, not misread', () => {
  const tagged = insertTextChunks(samplePng(), [{ keyword: 'Title', text: 'hello' }]);
  expect(() => readTextChunks(new Uint8Array([1, 2, 3]))).toThrow(/signature/);
  const flipped = tagged.slice();
  flipped[8 + 25 + 8 + 3] ^= 1; // a byte of the tEXt data (IHDR is 25 bytes with its header and CRC)
  expect(() => readTextChunks(flipped)).toThrow(/CRC/);
  expect(() => readTextChunks(tagged.subarray(0, tagged.length - 12))).toThrow(/IEND/);
  expect(() => readTextChunks(tagged.subarray(0, 40))).toThrow(/truncated/);
});
