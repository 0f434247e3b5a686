/**
 * The loader Worker: detects the format and parses a model file off the main thread. The
 * app terminates it to cancel a load, so it keeps no state.
 */
/// <reference lib="webworker" />
import { parseModel } from '../loaders/parseModel.ts';
import { ModelLoadProblem } from '../loaders/ModelLoadProblem.ts';
import type { BufferReply, ParseRequest, ParseResponse, ParseWorkerMessage } from './parseProtocol.ts';

declare const self: DedicatedWorkerGlobalScope;

function reply(message: ParseResponse, transfer: Transferable[] = []): void {
  self.postMessage(message, transfer);
}

/** Buffers asked of the app, by URL: settled when its reply comes. */
const awaitedBuffers = new Map<string, { resolve: (bytes: ArrayBuffer) => void; reject: (error: Error) => void }>();

function bufferFrom(jobId: number, url: string, name: string): Promise<ArrayBuffer> {
  return new Promise((resolve, reject) => {
    awaitedBuffers.set(url, { resolve, reject });
    reply({ type: 'needBuffer', jobId, url, name });
  });
}

function receiveBuffer(message: BufferReply): void {
  const awaited = awaitedBuffers.get(message.url);
  if (!awaited) return;
  awaitedBuffers.delete(message.url);
  if (message.type === 'buffer') awaited.resolve(message.bytes);
  else awaited.reject(new Error(message.problem));
}

self.onmessage = (event: MessageEvent<ParseWorkerMessage>) => {
  if (event.data.type === 'parse') void parse(event.data);
  else receiveBuffer(event.data);
};

async function parse(request: ParseRequest): Promise<void> {
  const { jobId, fileName, bytes, baseUrl, siblings } = request;
  const start = performance.now();
  try {
    const parsed = await parseModel(bytes, fileName, {
      baseUrl,
      siblings,
      draco: true,
      onStage: (stage) => reply({ type: 'stage', jobId, stage }),
      fetchBuffer: (url, name) => bufferFrom(jobId, url, name),
    });
    const { positions, indices } = parsed;
    // A URL load's bytes are not needed any more, and no reader returns a view of them: free
    // them now rather than at the next garbage collection, while the geometry Worker works.
    if (bytes instanceof ArrayBuffer) (bytes as ArrayBuffer & { transfer?: (length: number) => ArrayBuffer }).transfer?.(0);
    reply(
      {
        type: 'parsed',
        jobId,
        positions,
        indices,
        formatName: parsed.formatName,
        meshCount: parsed.meshCount,
        vertexCount: parsed.vertexCount,
        triangleCount: parsed.triangleCount,
        notes: parsed.notes,
        milliseconds: performance.now() - start,
      },
      [positions.buffer, ...(indices ? [indices.buffer] : [])],
    );
  } catch (error) {
    if (error instanceof ModelLoadProblem) reply({ type: 'failed', jobId, problem: error.problem, internal: false });
    else if (error instanceof RangeError && /allocation|memory|Array buffer/i.test(error.message)) {
      reply({ type: 'failed', jobId, problem: `the browser ran out of memory while reading it (${error.message})`, internal: false });
    } else
      reply({
        type: 'failed',
        jobId,
        problem: `reading it failed unexpectedly (${error instanceof Error ? error.message : String(error)})`,
        internal: true,
      });
  }
}
