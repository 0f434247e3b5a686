/**
 * The app's side of the loader Worker (parseWorker.ts): one Worker, started on first use,
 * one parse at a time. A parse cannot be interrupted, so cancel() terminates a busy Worker
 * and the next parse starts a fresh one. ModelLoader (src/loaders/) decides what to parse.
 */
import { LoadCancelled } from '../loaders/ModelLoadProblem.ts';
import type { BufferReply, ParseRequest, ParseResponse } from './parseProtocol.ts';

export type Parsed = Extract<ParseResponse, { type: 'parsed' }>;

/** What is wrong with the file (or that the Worker stopped), for the user. */
export class ParseFailed extends Error {}

/**
 * A Worker that has read a file this large is let go once it answers: its heap grew with
 * the file and would stay that large while the geometry Worker works (issue 14). A fresh
 * one starts in tens of ms, which a file this size does not notice.
 */
export const RETIRE_AFTER_BYTES = 16 * 1024 * 1024;

export class ParseWorkerClient {
  private worker: Worker | null = null;
  private busy = false;
  /** Ends the running parse as cancelled (its Worker is about to be terminated). */
  private abandon: (() => void) | null = null;

  /**
   * Parses in the Worker. `isCurrent` says whether the load still wants the answer (else
   * LoadCancelled); `onStage` hears the Worker's progress; `fetchBuffer` downloads what a
   * URL-loaded glTF names. Bytes of an ArrayBuffer are transferred.
   */
  parse(
    request: ParseRequest,
    isCurrent: () => boolean,
    onStage: (stage: string) => void,
    fetchBuffer: (url: string, name: string) => Promise<ArrayBuffer>,
  ): Promise<Parsed> {
    this.worker ??= new Worker(new URL('./parseWorker.ts', import.meta.url), { type: 'module' });
    const worker = this.worker;
    this.busy = true;
    const size = request.bytes instanceof Blob ? request.bytes.size : request.bytes.byteLength;
    return new Promise<Parsed>((resolve, reject) => {
      const done = () => {
        worker.removeEventListener('message', onMessage);
        worker.removeEventListener('error', onError);
        if (this.worker === worker) {
          this.busy = false;
          if (size >= RETIRE_AFTER_BYTES) {
            worker.terminate();
            this.worker = null;
          }
        }
        if (this.abandon === abandon) this.abandon = null;
      };
      // a terminated Worker answers nothing: without this the parse would wait forever
      const abandon = () => {
        done();
        reject(new LoadCancelled());
      };
      this.abandon = abandon;
      const onMessage = (event: MessageEvent<ParseResponse>) => {
        const response = event.data;
        if (response.jobId !== request.jobId) return;
        if (!isCurrent()) {
          done();
          reject(new LoadCancelled());
          return;
        }
        if (response.type === 'stage') {
          onStage(response.stage);
          return;
        }
        if (response.type === 'needBuffer') {
          const answer = (message: BufferReply, transfer: Transferable[] = []) => {
            if (this.worker === worker) worker.postMessage(message, transfer);
          };
          fetchBuffer(response.url, response.name).then(
            (bytes) => answer({ type: 'buffer', jobId: request.jobId, url: response.url, bytes }, [bytes]),
            (error: unknown) => {
              if (error instanceof LoadCancelled) return; // the Worker is terminated with the load
              const problem = error instanceof Error ? error.message : String(error);
              answer({ type: 'bufferFailed', jobId: request.jobId, url: response.url, problem });
            },
          );
          return;
        }
        done();
        if (response.type === 'parsed') resolve(response);
        else {
          if (response.internal) console.error(`[shading] loader worker: ${response.problem}`);
          reject(new ParseFailed(response.problem));
        }
      };
      const onError = (event: ErrorEvent) => {
        event.preventDefault();
        done();
        if (this.worker === worker) this.worker = null;
        worker.terminate();
        reject(new ParseFailed(`the loader Worker stopped (${event.message || 'out of memory?'})`));
      };
      worker.addEventListener('message', onMessage);
      worker.addEventListener('error', onError);
      worker.postMessage(request, request.bytes instanceof Blob ? [] : [request.bytes]);
    });
  }

  /** Stops a parse in progress (its Worker is terminated); an idle Worker is kept. */
  cancel(): void {
    if (this.worker && this.busy) {
      this.worker.terminate();
      this.worker = null;
      this.busy = false;
      this.abandon?.();
    }
  }
}
