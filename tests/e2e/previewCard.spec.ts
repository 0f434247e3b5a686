/**
 * What crawlers and link previews read (issue 26): robots.txt is a robots file (not the
 * app's index.html), and index.html carries a description and the preview card's Open
 * Graph and Twitter tags, whose image is a 1200x630 picture that the server sends.
 */
import { PNG } from 'pngjs';
import { test, expect } from './support/test.ts';

test('robots.txt is served as text and allows crawling', async ({ request }) => {
  const answer = await request.get('./robots.txt');
  expect(answer.status()).toBe(200);
  expect(answer.headers()['content-type']).toMatch(/^text\/plain/);
  const text = await answer.text();
  expect(text).toMatch(/^User-agent: \*$/m);
  expect(text).not.toContain('<html');
});

test('index.html: description, Open Graph and Twitter card tags; the card image is a 1200x630 PNG', async ({ page, request }) => {
  await page.goto('./');
  const content = (selector: string) => page.locator(selector).getAttribute('content');
  expect((await content('meta[name="description"]'))!.length).toBeGreaterThan(50);
  expect(await content('meta[property="og:title"]')).toBe('Geometry-based shading');
  expect((await content('meta[property="og:description"]'))!.length).toBeGreaterThan(50);
  expect(await content('meta[name="twitter:card"]')).toBe('summary_large_image');
  const image = new URL((await content('meta[property="og:image"]'))!, page.url()).href;
  const answer = await request.get(image);
  expect(answer.status(), image).toBe(200);
  const png = PNG.sync.read(await answer.body());
  expect([png.width, png.height]).toEqual([1200, 630]);
  expect([await content('meta[property="og:image:width"]'), await content('meta[property="og:image:height"]')]).toEqual(['1200', '630']);
  // a picture, not a blank: many distinct colours
  const colours = new Set<number>();
  for (let i = 0; i < png.data.length; i += 4 * 97) colours.add((png.data[i] << 16) | (png.data[i + 1] << 8) | png.data[i + 2]);
  expect(colours.size).toBeGreaterThan(200);
});
