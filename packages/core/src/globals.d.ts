// Core targets ES2022 without DOM or Node typings, so that nothing
// environment-specific slips in. These two encoders exist in every target
// (browsers, Web Workers, Node >= 11) and are all core uses of the host.
declare class TextEncoder {
  encode(input?: string): Uint8Array;
}
declare class TextDecoder {
  constructor(label?: string, options?: { fatal?: boolean });
  decode(input?: Uint8Array): string;
}
