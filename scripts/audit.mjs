#!/usr/bin/env node
// npm run audit: builds the app, serves it with vite preview on a free port, runs Lighthouse
// (desktop and mobile presets) in Debian's Chromium on SwiftShader and prints the four
// category scores, the total blocking time and the longest main-thread tasks.
// Targets (issue 26): accessibility 100, best practices 100, SEO >= 95; performance is
// reported only (SwiftShader makes it meaningless). Exits 1 when a target is missed.
// --runs N: N runs per preset, the median score printed (default 1). --json FILE: all results.
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:net';
import { writeFileSync } from 'node:fs';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import * as chromeLauncher from 'chrome-launcher';
import { chromiumPath, swiftShaderArgs } from './chromium.mjs';

const argument = (name) => {
  const i = process.argv.indexOf(name);
  return i < 0 ? undefined : process.argv[i + 1];
};
const runs = Number(argument('--runs') ?? 1);
const jsonFile = argument('--json');
const TARGETS = { accessibility: 100, 'best-practices': 100, seo: 95 };
const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'];

const freePort = () =>
  new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });

const port = await freePort();
const origin = `http://127.0.0.1:${port}/`;
const outDir = 'dist-audit';
console.log(`building into ${outDir}/ (SITE_URL=${origin}) ...`);
execFileSync('node_modules/.bin/vite', ['build', '--outDir', outDir, '--logLevel', 'warn'], {
  stdio: 'inherit',
  env: { ...process.env, SITE_URL: origin },
});

const preview = spawn(
  'node_modules/.bin/vite',
  ['preview', '--outDir', outDir, '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
  {
    stdio: 'ignore',
  },
);
let chrome;
try {
  for (let tries = 0; ; tries++) {
    const answer = await fetch(origin).catch(() => null);
    if (answer?.ok) break;
    if (tries > 100) throw new Error(`vite preview did not answer on ${origin}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  chrome = await chromeLauncher.launch({
    chromePath: chromiumPath,
    chromeFlags: ['--headless=new', ...swiftShaderArgs],
  });
  const results = {};
  for (const preset of ['desktop', 'mobile']) {
    results[preset] = [];
    for (let run = 0; run < runs; run++) {
      const { lhr } = await lighthouse(
        origin,
        { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: CATEGORIES },
        preset === 'desktop' ? desktopConfig : undefined,
      );
      results[preset].push(lhr);
    }
  }
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  let missed = 0;
  console.log(`\nLighthouse ${results.desktop[0].lighthouseVersion}, ${results.desktop[0].environment.hostUserAgent}`);
  console.log(`${runs} run(s) per preset, median; ${origin}\n`);
  console.log('| preset | performance | accessibility | best practices | SEO | total blocking time |');
  console.log('|---|---|---|---|---|---|');
  for (const [preset, lhrs] of Object.entries(results)) {
    // a category Lighthouse could not score (e.g. no LCP under load) counts as missing, not as 0
    const scored = (id) => lhrs.map((lhr) => lhr.categories[id].score).filter((v) => v !== null);
    const score = (id) => (scored(id).length ? median(scored(id).map((v) => Math.round(100 * v))) : NaN);
    const shown = (id) => (Number.isNaN(score(id)) ? 'not scored' : String(score(id)));
    const tbts = lhrs.map((lhr) => lhr.audits['total-blocking-time'].numericValue).filter(Number.isFinite);
    const tbt = tbts.length ? `${Math.round(median(tbts))} ms` : 'not measured';
    console.log(`| ${preset} | ${CATEGORIES.map(shown).join(' | ')} | ${tbt} |`);
    for (const lhr of lhrs) {
      const problems = ['largest-contentful-paint', 'total-blocking-time'].map((id) => lhr.audits[id].errorMessage).filter(Boolean);
      if (lhr.runtimeError || problems.length) console.log(`  ${preset}: ${lhr.runtimeError?.message ?? problems.join('; ')}`);
    }
    for (const [id, target] of Object.entries(TARGETS)) {
      if (!(score(id) >= target)) {
        missed++;
        const failing = lhrs[0].categories[id].auditRefs
          .map((ref) => lhrs[0].audits[ref.id])
          .filter((audit) => audit.score !== null && audit.score < 1 && audit.scoreDisplayMode !== 'informative')
          .map((audit) => audit.id);
        console.log(`  ${preset} ${id} ${score(id)} < ${target}: ${failing.join(', ')}`);
      }
    }
  }
  for (const [preset, lhrs] of Object.entries(results)) {
    const tasks = lhrs[0].audits['long-tasks']?.details?.items ?? [];
    console.log(`\n${preset}: long main-thread tasks (first run; ms from navigation start, as Lighthouse simulates them)`);
    for (const task of tasks.slice(0, 8)) console.log(`  ${Math.round(task.duration)} ms at ${Math.round(task.startTime)} ms: ${task.url}`);
    const bootup = lhrs[0].audits['bootup-time']?.details?.items ?? [];
    for (const item of bootup.slice(0, 4))
      console.log(
        `  script ${item.url}: ${Math.round(item.scripting)} ms scripting, ${Math.round(item.scriptParseCompile)} ms parse/compile`,
      );
  }
  if (jsonFile) writeFileSync(jsonFile, JSON.stringify(results));
  if (missed) {
    console.log(`\n${missed} target(s) missed`);
    process.exitCode = 1;
  } else console.log('\nevery target met (accessibility 100, best practices 100, SEO >= 95)');
} finally {
  await chrome?.kill();
  preview.kill();
}
