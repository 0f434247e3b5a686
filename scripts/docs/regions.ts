/**
 * Marked regions of the Markdown docs. Two kinds:
 * - generated: `<!-- generated:NAME -->` ... `<!-- /generated -->`, whose content a script
 *   rewrites from the code (the tables of docTables.ts);
 * - listed: `<!-- listed:NAME -->` ... `<!-- /listed -->`, hand-written tables whose first
 *   column must name exactly a set of things that exist (the src/ folders), so that a new or
 *   renamed folder fails the check instead of going unmentioned.
 * Pure text in, text out: updateDocs.ts does the file work.
 */

const GENERATED = /<!-- generated:([\w-]+) -->([\s\S]*?)<!-- \/generated -->/g;
const LISTED = /<!-- listed:([\w-]+) -->([\s\S]*?)<!-- \/listed -->/g;

/** The content a generated region holds: blank lines around it, so Markdown sees a separate block. */
export function regionContent(table: string): string {
  return `\n\n${table.trim()}\n\n`;
}

export interface RegionUpdate {
  /** The text with every generated region rewritten. */
  text: string;
  /** Names of the regions whose content differed from the generated one. */
  stale: string[];
  /** Names of every generated region found, stale or not. */
  found: string[];
  /** Malformed markers and regions no table exists for. */
  problems: string[];
}

/** Rewrites every generated region of `text` from `tables` (region name -> Markdown). */
export function updateRegions(text: string, tables: ReadonlyMap<string, string>, file: string): RegionUpdate {
  const stale: string[] = [];
  const found: string[] = [];
  const problems: string[] = [];
  const updated = text.replace(GENERATED, (whole, name: string, content: string) => {
    found.push(name);
    const table = tables.get(name);
    if (table === undefined) {
      problems.push(`${file}: region "generated:${name}" has no generator (known: ${[...tables.keys()].join(', ')})`);
      return whole;
    }
    const wanted = regionContent(table);
    if (content !== wanted) stale.push(name);
    return `<!-- generated:${name} -->${wanted}<!-- /generated -->`;
  });
  // A marker left without its partner would silently swallow or skip text: say so.
  const opens = (text.match(/<!-- generated:[\w-]+ -->/g) ?? []).length;
  const closes = (text.match(/<!-- \/generated -->/g) ?? []).length;
  if (opens !== found.length || closes !== found.length) {
    problems.push(`${file}: ${opens} "<!-- generated:... -->" and ${closes} "<!-- /generated -->" markers, ${found.length} complete regions`);
  }
  return { text: updated, stale, found, problems };
}

/** The first-column code spans of the table rows in each listed region, by region name. */
export function listedEntries(text: string): Map<string, string[]> {
  const lists = new Map<string, string[]>();
  for (const [, name, content] of text.matchAll(LISTED)) {
    const entries = content
      .split('\n')
      .map((line) => /^\|\s*`([^`]+)`/.exec(line.trim())?.[1])
      .filter((entry): entry is string => entry !== undefined);
    lists.set(name, [...(lists.get(name) ?? []), ...entries]);
  }
  return lists;
}

/** What a listed table gets wrong against the things that exist: missing and extra entries. */
export function compareListed(file: string, name: string, listed: readonly string[], existing: readonly string[]): string[] {
  const problems: string[] = [];
  for (const entry of existing) if (!listed.includes(entry)) problems.push(`${file}: the "${name}" table does not mention ${entry}`);
  for (const entry of listed) if (!existing.includes(entry)) problems.push(`${file}: the "${name}" table names ${entry}, which does not exist`);
  return problems;
}
