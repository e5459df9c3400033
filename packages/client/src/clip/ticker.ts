/** One requestAnimationFrame loop shared by every animated canvas on the page. */
type Tick = (now: number) => void;

const subscribers = new Set<Tick>();
let handle: number | undefined;

function loop(now: number): void {
  handle = undefined;
  for (const tick of [...subscribers]) tick(now);
  if (subscribers.size > 0 && handle === undefined) handle = requestAnimationFrame(loop);
}

export function onAnimationFrame(tick: Tick): () => void {
  subscribers.add(tick);
  if (handle === undefined) handle = requestAnimationFrame(loop);
  return () => {
    subscribers.delete(tick);
    if (subscribers.size === 0 && handle !== undefined) {
      cancelAnimationFrame(handle);
      handle = undefined;
    }
  };
}
