/**
 * Reads a Blob (a File) front to back through one buffer of its own, so that reading a big
 * file costs that buffer and not the file's size. A BYOB reader fills our buffer in place;
 * reading slices instead (Blob.slice().arrayBuffer(), even freed with transfer(0) at once)
 * leaves each slice's copy in Chromium's renderer until a garbage collection: measured, 37
 * MB for a 38 MB file read in 4 MB slices, against 2 MB through BYOB (issue 14).
 */
export class BlobReader {
  private buffer: ArrayBuffer;
  private readonly read: (into: Uint8Array) => Promise<Uint8Array | null>;
  private readonly cancel: () => Promise<void>;
  /** The unread bytes are buffer[head, tail). */
  private head = 0;
  private tail = 0;
  /** Bytes to drop from the stream before the next window (an advance past the window). */
  private skip = 0;
  private ended = false;
  /** File offset of buffer[head]. */
  position: number;

  constructor(blob: Blob, from: number, capacity: number) {
    this.buffer = new ArrayBuffer(capacity);
    this.position = from;
    const stream = blob.slice(from).stream();
    let byob: ReadableStreamBYOBReader | null;
    try {
      byob = stream.getReader({ mode: 'byob' });
    } catch {
      byob = null; // not a byte stream here: chunks are copied in
    }
    if (byob) {
      const reader = byob;
      this.cancel = () => reader.cancel();
      this.read = async (into) => {
        const { done, value } = await reader.read(into);
        if (value) this.buffer = value.buffer as ArrayBuffer;
        return done ? null : value!;
      };
    } else {
      const reader = stream.getReader();
      this.cancel = () => reader.cancel();
      let pending: Uint8Array | null = null;
      this.read = async (into) => {
        if (!pending || pending.length === 0) {
          const { done, value } = await reader.read();
          if (done) return null;
          pending = value;
        }
        const count = Math.min(into.length, pending.length);
        into.set(pending.subarray(0, count));
        pending = pending.subarray(count);
        return into.subarray(0, count);
      };
    }
  }

  /**
   * The unread bytes from `position`: as many as the buffer holds, fewer only at the end of
   * the file. Valid until the next call.
   */
  async window(): Promise<Uint8Array> {
    if (this.head > 0) {
      new Uint8Array(this.buffer).copyWithin(0, this.head, this.tail);
      this.tail -= this.head;
      this.head = 0;
    }
    while (!this.ended && (this.skip > 0 || this.tail < this.buffer.byteLength)) {
      const room = this.skip > 0 ? Math.min(this.skip, this.buffer.byteLength - this.tail) : this.buffer.byteLength - this.tail;
      const got = await this.read(new Uint8Array(this.buffer, this.tail, room));
      if (got === null) this.ended = true;
      else if (this.skip > 0) this.skip -= got.byteLength;
      else this.tail += got.byteLength;
    }
    return new Uint8Array(this.buffer, 0, this.tail);
  }

  /** Moves `position` on by `count` bytes, which may run past the current window. */
  advance(count: number): void {
    this.position += count;
    const unread = this.tail - this.head;
    if (count <= unread) this.head += count;
    else {
      this.skip += count - unread;
      this.head = this.tail = 0;
    }
  }

  /** Stops reading; the buffer is freed now. */
  close(): void {
    if (!this.ended) void this.cancel().catch(() => undefined);
    (this.buffer as ArrayBuffer & { transfer?: (length: number) => ArrayBuffer }).transfer?.(0);
  }
}
