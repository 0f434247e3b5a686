/**
 * The preview card's absolute URLs (issue 26): Open Graph wants absolute addresses, which
 * only the deployer knows. `SITE_URL=https://example.edu/courses/shading/ npm run build`
 * makes index.html's og:image absolute under that address and adds og:url and a canonical
 * link; without it the tags stay relative (./preview-card.png), which works in any subfolder.
 */
import type { Plugin } from 'vite';

/** The site address as the tags use it: absolute http(s), ending in '/'. Throws on anything else. */
export function normalizeSiteUrl(raw: string): string {
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    throw new Error(`SITE_URL must be an absolute http(s) address, not "${raw}"`);
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') throw new Error(`SITE_URL must be http(s), not ${url.protocol}`);
  url.search = '';
  url.hash = '';
  if (!url.pathname.endsWith('/')) url.pathname = url.pathname.replace(/\/[^/]*\.html$/, '/').replace(/([^/])$/, '$1/');
  return url.href;
}

const escape = (text: string) => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** index.html with the card's relative image made absolute under `site`, og:url and the canonical link added. */
export function withSiteUrl(html: string, site: string): string {
  const image = /(<meta property="og:image" content=")\.\/([^"]+)(")/;
  if (!image.test(html)) throw new Error('index.html has no relative og:image to make absolute');
  const absolute = html.replace(
    image,
    (_, start: string, path: string, end: string) => `${start}${escape(new URL(path, site).href)}${end}`,
  );
  const tags = `<meta property="og:url" content="${escape(site)}" />\n    <link rel="canonical" href="${escape(site)}" />\n  </head>`;
  return absolute.replace('</head>', tags);
}

export function siteUrl(): Plugin {
  const raw = process.env.SITE_URL;
  const site = raw ? normalizeSiteUrl(raw) : null;
  return {
    name: 'shading:site-url',
    apply: 'build',
    transformIndexHtml(html, context) {
      if (!site || !/(^|[/\\])index\.html$/.test(context.filename)) return html;
      return withSiteUrl(html, site);
    },
  };
}
