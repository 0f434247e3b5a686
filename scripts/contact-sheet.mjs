// Tiles PNG screenshots into one image, for looking at many views at once.
// Usage: node scripts/contact-sheet.mjs out.png columns in1.png in2.png ...
import { PNG } from 'pngjs';
import { readFileSync, writeFileSync } from 'node:fs';

const [out, columnsArg, ...inputs] = process.argv.slice(2);
const columns = Number(columnsArg);
const images = inputs.map((file) => PNG.sync.read(readFileSync(file)));
const cellWidth = Math.max(...images.map((i) => i.width));
const cellHeight = Math.max(...images.map((i) => i.height));
const rows = Math.ceil(images.length / columns);
const sheet = new PNG({ width: cellWidth * columns, height: cellHeight * rows });
images.forEach((image, n) => {
  const x0 = (n % columns) * cellWidth;
  const y0 = Math.floor(n / columns) * cellHeight;
  PNG.bitblt(image, sheet, 0, 0, image.width, image.height, x0, y0);
});
writeFileSync(out, PNG.sync.write(sheet));
