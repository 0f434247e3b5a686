/** The built app served from a second port for one spec file, so that a host page there is cross-origin to the app. */
import { test } from './test.ts';
import { serveBuiltApp, type StaticServer } from './staticServer.ts';

export function servedOnSecondOrigin(): { readonly origin: string } {
  let server: StaticServer | null = null;
  test.beforeAll(async () => {
    server = await serveBuiltApp();
  });
  test.afterAll(async () => {
    await server?.close();
  });
  return {
    get origin() {
      if (!server) throw new Error('the second origin is served from beforeAll on');
      return server.origin;
    },
  };
}
