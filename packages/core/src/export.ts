// Entry point @crowdanim/core/export: a clip as skinned glTF 2.0, BVH and DragonBones JSON (uses glTF-Transform; no planck, no tfjs).
export * from './export/hierarchy.js';
export * from './export/rig.js';
export * from './export/takes.js';
export * from './export/gltf.js';
export * from './export/bvh.js';
export * from './export/dragonbones.js';
export * from './export/svg.js';
