/** The noise generators a configuration can name. */
export type RngKind = 'builtin' | 'seeded' | 'chaos';

/**
 * Serialisable snapshot of a generator. `builtin` (Math.random) has no state
 * that can be captured, so it cannot be checkpointed or replayed.
 */
export type RngState =
  | { kind: 'builtin' }
  | { kind: 'seeded'; words: [number, number, number, number] }
  | { kind: 'chaos'; x: number; perturb: [number, number, number, number]; steps: number };

/** A source of uniform numbers in [0, 1). All randomness in core flows through one. */
export interface Rng {
  readonly kind: RngKind;
  /** Uniform in [0, 1). */
  next(): number;
  /** A JSON-serialisable snapshot from which `restoreRng` continues the exact sequence. */
  getState(): RngState;
}
