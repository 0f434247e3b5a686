/** Which model URLs may be fetched: absolute http(s) only. */
export type ModelUrlCheck = { url: URL; problem: null } | { url: null; problem: string };

export function checkModelUrl(raw: string): ModelUrlCheck {
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    return { url: null, problem: 'it is not an absolute http:// or https:// URL' };
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    return { url: null, problem: `only http:// and https:// URLs can be loaded, not ${url.protocol}` };
  }
  return { url, problem: null };
}

/** The file name a URL points to, for messages and format hints. */
export function fileNameOfUrl(url: URL): string {
  const last = url.pathname.split('/').filter(Boolean).pop();
  if (!last) return url.host;
  try {
    return decodeURIComponent(last);
  } catch {
    return last;
  }
}
