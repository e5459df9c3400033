// Entry point @crowdanim/core/clip: clip encoding without tfjs or planck.
export * from './clip/codec.js';
