/**
 * frame.evaluate (and so page.evaluate) without a promise left pending across the DevTools
 * protocol. Used by the e2e tests (tests/e2e/support/test.ts) and the bench and report scripts.
 *
 * Chromium's protocol holds the promise it awaits for an evaluate only weakly. Under GC
 * pressure, on these 2-core machines, it sometimes reports a still-pending one collected and
 * Playwright throws "Resulting promise was garbage collected", failing a run whose app was
 * fine. Here the function runs exactly as before, but a promise it returns is kept in the page
 * and read back with short synchronous evaluates until it settles: the protocol never awaits.
 * String expressions, and functions that answer at once, cost one evaluate as before.
 */

const POLL_MS = [2, 5, 10, 20];

/** Patches Playwright's Frame class once per process; `browser` only lends it a page. */
export async function installSettledEvaluate(browser) {
  const page = await browser.newPage();
  const frameClass = Object.getPrototypeOf(page.mainFrame());
  await page.close();
  if (frameClass.settledEvaluate) return;
  const playwrightEvaluate = frameClass.evaluate;

  async function evaluate(pageFunction, arg, options) {
    if (typeof pageFunction !== 'function') return playwrightEvaluate.call(this, pageFunction, arg, options);
    const callSite = new Error('evaluate').stack ?? '';
    const started = await playwrightEvaluate.call(this, startInPage, { source: String(pageFunction), arg }, options);
    if (started.settled) return started.value;
    for (let poll = 0; ; poll++) {
      await new Promise((resolve) => setTimeout(resolve, POLL_MS[Math.min(poll, POLL_MS.length - 1)]));
      const answer = await playwrightEvaluate.call(this, readInPage, started.id);
      if (answer.state === 'pending') continue;
      if (answer.state === 'fulfilled') return answer.value;
      if (answer.state === 'lost') throw new Error('evaluate: the page was reloaded before the answer came');
      const error = answer.error instanceof Error ? answer.error : new Error(String(answer.error));
      error.stack = `${error.stack ?? error.message}\n--- awaited at ---\n${callSite.split('\n').slice(2).join('\n')}`;
      throw error;
    }
  }
  Object.assign(frameClass, { evaluate, settledEvaluate: true });
}

// Runs in the page. The function's source is evaluated as Playwright's own evaluate does.
function startInPage({ source, arg }) {
  const answer = (0, eval)(`(${source})`)(arg);
  if (!answer || typeof answer.then !== 'function') return { settled: true, value: answer };
  const table = (globalThis.__settledEvaluate ??= { next: 1, answers: new Map() });
  const id = table.next++;
  table.answers.set(id, { state: 'pending' });
  answer.then(
    (value) => table.answers.set(id, { state: 'fulfilled', value }),
    (error) => table.answers.set(id, { state: 'rejected', error }),
  );
  return { settled: false, id };
}

function readInPage(id) {
  const table = globalThis.__settledEvaluate;
  const answer = table?.answers.get(id);
  if (!answer) return { state: 'lost' };
  if (answer.state !== 'pending') table.answers.delete(id);
  return answer;
}
