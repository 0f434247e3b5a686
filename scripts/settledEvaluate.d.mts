import type { Browser } from '@playwright/test';
export function installSettledEvaluate(browser: Browser): Promise<void>;
