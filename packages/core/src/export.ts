// Entry point @crowdanim/core/export: a clip as glTF 2.0 and BVH (uses glTF-Transform; no planck, no tfjs).
export * from './export/hierarchy.js';
export * from './export/gltf.js';
export * from './export/bvh.js';
export * from './export/svg.js';
