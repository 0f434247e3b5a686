/**
 * Scanned models on hosts that send CORS headers (GitHub's raw file host sends
 * Access-Control-Allow-Origin: *). Sizes marked exact were checked byte for byte against the
 * same files in the project's shared test models; the others are estimates (Lucy: 50k float
 * vertices and 100k faces of binary PLY; the collection's own README: "~10MB .obj"), and the
 * exact size shows in the progress bar once the download starts.
 */
export interface CatalogEntry {
  id: string;
  label: string;
  url: string;
  format: string;
  /** Download size in bytes. */
  bytes: number;
  exactSize: boolean;
  /** Known triangle count, or null where not checked. */
  triangles: number | null;
  source: string;
}

const COMMON = 'https://raw.githubusercontent.com/alecjacobson/common-3d-test-models/master/data';
const THREE_EXAMPLES = 'https://raw.githubusercontent.com/mrdoob/three.js/dev/examples/models';

export const CATALOG: readonly CatalogEntry[] = [
  {
    id: 'stanford-bunny',
    label: 'Stanford Bunny',
    url: `${COMMON}/stanford-bunny.obj`,
    format: 'OBJ',
    bytes: 2_408_417,
    exactSize: true,
    triangles: 69_451,
    source: 'Stanford 3D Scanning Repository, via alecjacobson/common-3d-test-models',
  },
  {
    id: 'fandisk',
    label: 'Fandisk (CAD, sharp creases)',
    url: `${COMMON}/fandisk.obj`,
    format: 'OBJ',
    bytes: 379_559,
    exactSize: true,
    triangles: 12_946,
    source: 'Hoppe, via alecjacobson/common-3d-test-models',
  },
  {
    id: 'lucy-100k',
    label: 'Lucy (100k triangles)',
    url: `${THREE_EXAMPLES}/ply/binary/Lucy100k.ply`,
    format: 'binary PLY',
    bytes: 1_950_000,
    exactSize: false,
    triangles: null,
    source: 'Stanford 3D Scanning Repository, via the three.js examples',
  },
  {
    id: 'armadillo',
    label: 'Stanford Armadillo',
    url: `${COMMON}/armadillo.obj`,
    format: 'OBJ',
    bytes: 10_000_000,
    exactSize: false,
    triangles: null,
    source: 'Stanford 3D Scanning Repository, via alecjacobson/common-3d-test-models',
  },
  {
    id: 'happy-buddha',
    label: 'Happy Buddha',
    url: `${COMMON}/happy.obj`,
    format: 'OBJ',
    bytes: 10_000_000,
    exactSize: false,
    triangles: null,
    source: 'Stanford 3D Scanning Repository, via alecjacobson/common-3d-test-models',
  },
  {
    id: 'xyz-dragon',
    label: 'XYZ RGB Dragon',
    url: `${COMMON}/xyzrgb_dragon.obj`,
    format: 'OBJ',
    bytes: 10_000_000,
    exactSize: false,
    triangles: null,
    source: 'Stanford 3D Scanning Repository, via alecjacobson/common-3d-test-models',
  },
];

export function catalogLabel(entry: CatalogEntry): string {
  const megabytes = entry.bytes / (1024 * 1024);
  const size = `${entry.exactSize ? '' : '~'}${megabytes < 10 ? megabytes.toFixed(1) : megabytes.toFixed(0)} MB`;
  return `${entry.label} (${entry.format}, ${size})`;
}
