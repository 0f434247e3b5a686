/**
 * The `test` every e2e spec imports: Playwright's, with evaluate made safe against the
 * protocol's weakly held promises (scripts/settledEvaluate.mjs).
 */
import { test as playwrightTest } from '@playwright/test';
import { installSettledEvaluate } from '../../../scripts/settledEvaluate.mjs';

export const test = playwrightTest.extend<object, { settledEvaluate: void }>({
  settledEvaluate: [
    async ({ browser }, use) => {
      await installSettledEvaluate(browser);
      await use();
    },
    { scope: 'worker', auto: true },
  ],
});

export { expect } from '@playwright/test';
