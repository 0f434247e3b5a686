// Replaces the text between two marker comments of a Markdown file: how `npm run report` and
// `npm run bench` keep the README's measured numbers equal to what they measured.

/** `text` with the region between `begin` and `end` replaced by `body`; throws when a marker is missing. */
export function replaceRegion(text, begin, end, body) {
  const [from, to] = [text.indexOf(begin), text.indexOf(end)];
  if (from < 0 || to < from) throw new Error(`the file lacks the markers ${begin} ... ${end}`);
  return `${text.slice(0, from + begin.length)}\n\n${body}\n\n${text.slice(to)}`;
}
