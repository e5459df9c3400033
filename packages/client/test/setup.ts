import { cleanup } from '@testing-library/react';
import { afterEach, vi } from 'vitest';

/**
 * The DOM of the tests (happy-dom) has no canvas: a recording stub stands in for the 2D context, so the
 * renderer runs (and can be inspected) without the native canvas package.
 */
function fakeContext(canvas: HTMLCanvasElement): CanvasRenderingContext2D {
  const calls: string[] = [];
  const target: Record<string | symbol, unknown> = { canvas, __calls: calls };
  return new Proxy(target, {
    get(t, key) {
      if (key in t) return t[key];
      if (typeof key === 'string' && /^(measureText)$/.test(key)) return () => ({ width: 10 });
      return (...args: unknown[]) => {
        calls.push(`${String(key)}(${args.map((a) => (typeof a === 'number' ? a.toFixed(1) : typeof a)).join(',')})`);
      };
    },
    set(t, key, value) {
      t[key] = value;
      return true;
    },
  }) as unknown as CanvasRenderingContext2D;
}

const contexts = new WeakMap<HTMLCanvasElement, CanvasRenderingContext2D>();
Object.defineProperty(HTMLCanvasElement.prototype, 'getContext', {
  configurable: true,
  value(this: HTMLCanvasElement, kind: string) {
    if (kind !== '2d') return null;
    let ctx = contexts.get(this);
    if (!ctx) {
      ctx = fakeContext(this);
      contexts.set(this, ctx);
    }
    return ctx;
  },
});

afterEach(() => {
  cleanup();
  localStorage.clear();
  vi.restoreAllMocks();
  vi.unstubAllGlobals();
});
