/**
 * A reader of the PLY header only, to check a file before its body is read:
 * which elements it has, whether the body can hold what the header declares.
 */
import { ModelLoadProblem } from './ModelLoadProblem.ts';

export interface PlyProperty {
  name: string;
  type: string;
  /** For lists: the type of the count and of the items. */
  countType?: string;
  itemType?: string;
}

export interface PlyElement {
  name: string;
  count: number;
  properties: PlyProperty[];
}

export interface PlyHeader {
  format: 'ascii' | 'binary_little_endian' | 'binary_big_endian';
  elements: PlyElement[];
  /** Bytes up to and including the line end after end_header. */
  headerLength: number;
}

const TYPE_SIZES: Record<string, number> = {
  char: 1,
  uchar: 1,
  int8: 1,
  uint8: 1,
  short: 2,
  ushort: 2,
  int16: 2,
  uint16: 2,
  int: 4,
  uint: 4,
  int32: 4,
  uint32: 4,
  float: 4,
  float32: 4,
  double: 8,
  float64: 8,
};

export function readPlyHeader(bytes: Uint8Array): PlyHeader {
  const limit = Math.min(bytes.length, 1 << 16);
  let text = '';
  for (let i = 0; i < limit; i++) text += String.fromCharCode(bytes[i]);
  const match = /end_header[ \t]*(\r\n|\r|\n)/.exec(text);
  if (!match) {
    throw new ModelLoadProblem('its PLY header has no end_header line: the file is truncated or not a PLY file');
  }
  const headerLength = match.index + match[0].length;
  const lines = text.slice(0, match.index).split(/\r\n|\r|\n/);
  let format: PlyHeader['format'] | null = null;
  const elements: PlyElement[] = [];
  for (const rawLine of lines) {
    const fields = rawLine.trim().split(/\s+/);
    switch (fields[0]) {
      case 'format':
        if (fields[1] !== 'ascii' && fields[1] !== 'binary_little_endian' && fields[1] !== 'binary_big_endian') {
          throw new ModelLoadProblem(`its PLY format "${fields[1] ?? ''}" is not ascii, binary_little_endian or binary_big_endian`);
        }
        format = fields[1];
        break;
      case 'element': {
        const count = Number(fields[2]);
        if (!Number.isInteger(count) || count < 0)
          throw new ModelLoadProblem(`its PLY header declares element "${fields[1] ?? ''}" with a bad count "${fields[2] ?? ''}"`);
        elements.push({ name: fields[1] ?? '', count, properties: [] });
        break;
      }
      case 'property': {
        const element = elements[elements.length - 1];
        if (!element) throw new ModelLoadProblem('its PLY header has a property before any element');
        const property: PlyProperty =
          fields[1] === 'list'
            ? { type: 'list', countType: fields[2], itemType: fields[3], name: fields[4] ?? '' }
            : { type: fields[1] ?? '', name: fields[2] ?? '' };
        for (const type of property.type === 'list' ? [property.countType, property.itemType] : [property.type]) {
          if (!type || !(type in TYPE_SIZES))
            throw new ModelLoadProblem(`its PLY property "${property.name}" has an unknown type "${type ?? ''}"`);
        }
        element.properties.push(property);
        break;
      }
      default:
        break;
    }
  }
  if (!format) throw new ModelLoadProblem('its PLY header has no format line');
  return { format, elements, headerLength };
}

/** Smallest byte size an element's records can have in a binary file (lists of faces hold >= 3 items). */
export function minimumBinarySize(element: PlyElement): number {
  let size = 0;
  for (const property of element.properties) {
    if (property.type === 'list') {
      const minimumItems = element.name === 'face' ? 3 : 0;
      size += TYPE_SIZES[property.countType!] + minimumItems * TYPE_SIZES[property.itemType!];
    } else {
      size += TYPE_SIZES[property.type];
    }
  }
  return size * element.count;
}
