/**
 * src/modes/index.ts and texts.ts written from src/modes/folders.txt (scripts/modeIndex.mjs)
 * before every build and when the dev server starts, and again when the list changes while it
 * runs: a student who adds a style's line sees it in `npm run dev` and `npm run build` without
 * a step of his own. Only stale files are written (nothing, in a current checkout). Always this
 * checkout's files, whatever root a script builds with.
 */
import type { Logger, Plugin } from 'vite';
import { resolve } from 'node:path';
import { FOLDER_LIST, updateModeIndex } from '../modeIndex.mjs';

const list = resolve(import.meta.dirname, '../..', FOLDER_LIST);

async function update(logger: Logger): Promise<void> {
  const { written } = await updateModeIndex(undefined, 'write');
  for (const file of written) logger.info(`modes: ${file} rewritten from ${FOLDER_LIST}`);
}

export function modeIndex(): Plugin {
  let logger: Logger | undefined;
  return {
    name: 'shading:mode-index',
    configResolved(config) {
      logger = config.logger;
    },
    async buildStart() {
      await update(logger!);
    },
    configureServer(server) {
      server.watcher.add(list);
      server.watcher.on('change', (file) => {
        if (resolve(file) === list) update(server.config.logger).catch((error: unknown) => server.config.logger.error(String(error)));
      });
    },
  };
}
