/** What the editor has selected: nothing, one body or one joint (by name). */
export type Selection = { kind: 'none' } | { kind: 'body'; name: string } | { kind: 'joint'; name: string };

export const NOTHING: Selection = Object.freeze({ kind: 'none' }) as Selection;
