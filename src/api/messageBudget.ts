/**
 * Sizes an untrusted postMessage payload without serialising it: a walk that stops as
 * soon as the budget is spent, so a 4M-element array costs no more than a small one.
 * Binary payloads (ArrayBuffer, typed arrays, Blob, ...) are refused outright: no message
 * of the embed API carries bytes, and JSON.stringify would count a 16 MB buffer as "{}".
 */

export type BudgetVerdict = { ok: true } | { ok: false; reason: 'binary' | 'oversize' | 'cyclic' | 'deep' | 'not-plain'; message: string };

const MAX_DEPTH = 16;

export function checkMessageBudget(data: unknown, maxBytes: number): BudgetVerdict {
  let spent = 0;
  const onPath = new Set<object>();
  const over = (): BudgetVerdict => ({ ok: false, reason: 'oversize', message: `message is larger than ${maxBytes} bytes` });

  // returns null while within budget
  const walk = (value: unknown, depth: number): BudgetVerdict | null => {
    if (typeof value === 'string') spent += value.length + 2;
    else if (value === null || typeof value !== 'object')
      spent += 8; // numbers, booleans, undefined, bigint
    else {
      if (isBinary(value))
        return { ok: false, reason: 'binary', message: 'binary payloads (ArrayBuffer, typed arrays, Blob) are not accepted' };
      const prototype = Object.getPrototypeOf(value);
      if (!Array.isArray(value) && prototype !== Object.prototype && prototype !== null) {
        return { ok: false, reason: 'not-plain', message: 'message must be made of plain objects, arrays, strings, numbers and booleans' };
      }
      if (onPath.has(value)) return { ok: false, reason: 'cyclic', message: 'message refers to itself (cyclic); not accepted' };
      if (depth > MAX_DEPTH) return { ok: false, reason: 'deep', message: `message is nested more than ${MAX_DEPTH} levels deep` };
      spent += 2;
      onPath.add(value);
      // keys are counted and checked one at a time: a huge array stops at the budget
      if (Array.isArray(value)) {
        for (let i = 0; i < value.length; i++) {
          spent += 1;
          if (spent > maxBytes) return over();
          const verdict = walk(value[i], depth + 1);
          if (verdict) return verdict;
        }
      } else {
        for (const key in value) {
          if (!Object.hasOwn(value, key)) continue;
          spent += key.length + 4;
          if (spent > maxBytes) return over();
          const verdict = walk((value as Record<string, unknown>)[key], depth + 1);
          if (verdict) return verdict;
        }
      }
      onPath.delete(value);
    }
    return spent > maxBytes ? over() : null;
  };
  return walk(data, 0) ?? { ok: true };
}

function isBinary(value: object): boolean {
  return (
    ArrayBuffer.isView(value) ||
    value instanceof ArrayBuffer ||
    (typeof SharedArrayBuffer !== 'undefined' && value instanceof SharedArrayBuffer) ||
    (typeof Blob !== 'undefined' && value instanceof Blob) ||
    (typeof ImageBitmap !== 'undefined' && value instanceof ImageBitmap) ||
    (typeof MessagePort !== 'undefined' && value instanceof MessagePort)
  );
}
