/** SITE_URL at build time (scripts/vite/siteUrl.ts): the preview card's URLs made absolute. */
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { normalizeSiteUrl, withSiteUrl } from '../../scripts/vite/siteUrl.ts';

const indexHtml = readFileSync(new URL('../../index.html', import.meta.url), 'utf8');

test('the site address ends in a slash, keeps its subfolder, and must be absolute http(s)', () => {
  expect(normalizeSiteUrl('https://example.edu/courses/shading')).toBe('https://example.edu/courses/shading/');
  expect(normalizeSiteUrl('https://example.edu/courses/shading/index.html?x=1#y')).toBe('https://example.edu/courses/shading/');
  expect(normalizeSiteUrl('https://example.edu')).toBe('https://example.edu/');
  expect(() => normalizeSiteUrl('/courses/shading/')).toThrow(/absolute/);
  expect(() => normalizeSiteUrl('ftp://example.edu/')).toThrow(/http/);
});

test("index.html's card image becomes absolute under the site, with og:url and a canonical link", () => {
  expect(indexHtml).toContain('<meta property="og:image" content="./preview-card.png" />');
  expect(indexHtml).not.toContain('rel="canonical"');
  const site = 'https://example.edu/courses/shading/';
  const built = withSiteUrl(indexHtml, site);
  expect(built).toContain('<meta property="og:image" content="https://example.edu/courses/shading/preview-card.png" />');
  expect(built).toContain(`<meta property="og:url" content="${site}" />`);
  expect(built).toContain(`<link rel="canonical" href="${site}" />`);
  expect(built.indexOf('rel="canonical"')).toBeLessThan(built.indexOf('</head>'));
  expect(() => withSiteUrl('<html><head></head></html>', site)).toThrow(/og:image/);
});
