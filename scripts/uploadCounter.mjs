// Counts what a page uploads into WebGL buffers (issue 14): every gl.bufferData and
// gl.bufferSubData call with data, its target and its bytes, and buffers created and
// deleted. Pass `countUploads` to page.addInitScript; read window.__uploads.
// Shared by scripts/bench.mjs and tests/e2e/uploads.spec.ts.
export function countUploads() {
  const uploads = { calls: [], created: 0, deleted: 0 };
  window.__uploads = uploads;
  const proto = WebGL2RenderingContext.prototype;
  const { bufferData, bufferSubData, createBuffer, deleteBuffer } = proto;
  // bytes of an ArrayBufferView from srcOffset (elements), length elements (0: to the end)
  const viewBytes = (view, srcOffset = 0, length = 0) => {
    const bytesPerElement = view.BYTES_PER_ELEMENT ?? 1;
    return length ? length * bytesPerElement : view.byteLength - srcOffset * bytesPerElement;
  };
  proto.bufferData = function (target, data, usage, srcOffset, length) {
    // a size alone allocates without uploading (three's read-back pixel buffers)
    if (typeof data !== 'number' && data)
      uploads.calls.push({
        kind: 'bufferData',
        target,
        bytes: ArrayBuffer.isView(data) ? viewBytes(data, srcOffset, length) : data.byteLength,
      });
    return bufferData.apply(this, arguments);
  };
  proto.bufferSubData = function (target, dstOffset, data, srcOffset, length) {
    uploads.calls.push({
      kind: 'bufferSubData',
      target,
      bytes: ArrayBuffer.isView(data) ? viewBytes(data, srcOffset, length) : data.byteLength,
    });
    return bufferSubData.apply(this, arguments);
  };
  proto.createBuffer = function () {
    uploads.created++;
    return createBuffer.apply(this, arguments);
  };
  proto.deleteBuffer = function (buffer) {
    if (buffer) uploads.deleted++;
    return deleteBuffer.apply(this, arguments);
  };
}

/** WebGL's target numbers, for reading the calls. */
export const ARRAY_BUFFER = 0x8892;
export const ELEMENT_ARRAY_BUFFER = 0x8893;
