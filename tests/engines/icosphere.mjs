// A unit icosphere (icosahedron subdivided 3 times) as a binary little-endian PLY.
export const ICOSPHERE_VERTICES = 642;
export const ICOSPHERE_TRIANGLES = 1280;

function icosphere(levels) {
  const t = (1 + Math.sqrt(5)) / 2;
  const vertices = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ].map((v) => v.map((c) => c / Math.hypot(...v)));
  let faces = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  for (let level = 0; level < levels; level++) {
    const midpoints = new Map();
    const midpoint = (a, b) => {
      const key = a < b ? `${a}-${b}` : `${b}-${a}`;
      if (!midpoints.has(key)) {
        const m = vertices[a].map((c, i) => c + vertices[b][i]);
        const length = Math.hypot(...m);
        vertices.push(m.map((c) => c / length));
        midpoints.set(key, vertices.length - 1);
      }
      return midpoints.get(key);
    };
    faces = faces.flatMap(([a, b, c]) => {
      const ab = midpoint(a, b),
        bc = midpoint(b, c),
        ca = midpoint(c, a);
      return [
        [a, ab, ca],
        [b, bc, ab],
        [c, ca, bc],
        [ab, bc, ca],
      ];
    });
  }
  return { vertices, faces };
}

export function icospherePly() {
  const { vertices, faces } = icosphere(3);
  const header = `ply\nformat binary_little_endian 1.0\nelement vertex ${vertices.length}\nproperty float x\nproperty float y\nproperty float z\nelement face ${faces.length}\nproperty list uchar int vertex_indices\nend_header\n`;
  const body = Buffer.alloc(vertices.length * 12 + faces.length * 13);
  let offset = 0;
  for (const v of vertices) for (const c of v) offset = body.writeFloatLE(c, offset);
  for (const f of faces) {
    offset = body.writeUInt8(3, offset);
    for (const i of f) offset = body.writeInt32LE(i, offset);
  }
  return Buffer.concat([Buffer.from(header, 'latin1'), body]);
}
