import type { Page } from '@playwright/test';
import { test, expect } from './support/test.ts';
import { servedOnSecondOrigin } from './support/secondOrigin.ts';

// The host page (embed-example.html) is served from a second port, so the app in its
// iframe is cross-origin to its host.
const hostServer = servedOnSecondOrigin();

async function openHost(page: Page, baseURL: string, appQuery = ''): Promise<void> {
  const app = new URL(`./index.html${appQuery}`, baseURL).href;
  await page.goto(`${hostServer.origin}/embed-example.html?app=${encodeURIComponent(app)}`);
  await page.waitForFunction(
    () => (window as unknown as { embedHost?: { events: { type: string }[] } }).embedHost?.events.some((e) => e.type === 'ready'),
    null,
    { timeout: 60_000 },
  );
}

type Host = {
  send(m: object): Promise<{ type: string; value?: any; message?: string }>;
  postRaw(m: unknown, ms?: number): Promise<{ type: string; message?: string } | null>;
};

test('a host page on another origin drives the app: get, set, snapshot', async ({ page, baseURL }) => {
  const chunks: string[] = [];
  page.on('request', (request) => chunks.push(request.url()));
  await openHost(page, baseURL!);
  const results = await page.evaluate(async () => {
    const host = (window as unknown as { embedHost: Host }).embedHost;
    const before = await host.send({ type: 'get' });
    const set = await host.send({ type: 'set', patch: { mode: 'enhanced-gooch', sigma: 3 } });
    const snapshot = await host.send({ type: 'snapshot' });
    const invalid = await host.send({ type: 'set', patch: { mode: 'no-such-mode' } });
    return {
      before: before.value.mode,
      after: set.value.mode,
      sigma: set.value.sigma,
      snapshot: String(snapshot.value).slice(0, 22),
      invalidMode: invalid.value.mode,
    };
  });
  expect(results.before).toBe('enhanced-blinn-phong');
  expect(results.after).toBe('enhanced-gooch');
  expect(results.sigma).toBe(3);
  expect(results.snapshot).toBe('data:image/png;base64,');
  expect(results.invalidMode).toBe('enhanced-gooch'); // ignored with a warning, not applied
  // the embed has no panel, so lil-gui's chunk was never fetched
  expect(chunks.some((url) => /ControlPanel/.test(url))).toBe(false);
  expect(await page.frameLocator('#figure').locator('.lil-gui').count()).toBe(0);
});

test('malformed, oversized and cyclic messages get an error reply, and the app keeps working', async ({ page, baseURL }) => {
  await openHost(page, baseURL!);
  const replies = await page.evaluate(async () => {
    const host = (window as unknown as { embedHost: Host }).embedHost;
    const cyclic: Record<string, unknown> = { type: 'get' };
    cyclic.self = cyclic;
    return {
      notObject: await host.postRaw('hello'),
      unknownType: await host.postRaw({ type: 'explode' }),
      oversized: await host.postRaw({ type: 'set', patch: { mode: 'x'.repeat(100_000) } }),
      cyclic: await host.postRaw(cyclic),
      patchless: await host.postRaw({ type: 'set' }),
      stillWorks: (await host.send({ type: 'get' })).value.model,
    };
  });
  expect(replies.notObject?.type).toBe('error');
  expect(replies.unknownType?.message).toContain('type must be one of');
  expect(replies.oversized?.message).toContain('larger than');
  expect(replies.cyclic?.message).toContain('cyclic');
  expect(replies.patchless?.message).toContain('patch');
  expect(replies.stillWorks).toBe('bumpy');
});

test('origins= limits who may talk: unlisted origins get nothing; by default others may read but not set', async ({ page, baseURL }) => {
  const host = (appQuery: string) =>
    `${hostServer.origin}/embed-example.html?trust=0&app=${encodeURIComponent(new URL(`./index.html${appQuery}`, baseURL).href)}`;

  // Only https://allowed.example may talk: this host hears nothing, not even 'ready'.
  await page.goto(host('?origins=https://allowed.example'));
  const unlisted = await page.evaluate(async () => {
    const embedHost = (window as unknown as { embedHost: Host & { events: { type: string }[] } }).embedHost;
    const reply = await embedHost.postRaw({ type: 'get' }, 8000);
    return { reply, events: embedHost.events.length };
  });
  expect(unlisted.reply).toBeNull();
  expect(unlisted.events).toBe(0);

  // No origins=: any origin may read, only the app's own may set.
  await page.goto(host(''));
  await page.waitForFunction(
    () => (window as unknown as { embedHost: { events: { type: string }[] } }).embedHost.events.some((e) => e.type === 'ready'),
    null,
    { timeout: 60_000 },
  );
  const readOnly = await page.evaluate(async () => {
    const embedHost = (window as unknown as { embedHost: Host }).embedHost;
    return { get: await embedHost.send({ type: 'get' }), set: await embedHost.send({ type: 'set', patch: { mode: 'toon' } }) };
  });
  expect(readOnly.get.type).toBe('result');
  expect(readOnly.set.type).toBe('error');
  expect(readOnly.set.message).toContain('may read but not set');
});
