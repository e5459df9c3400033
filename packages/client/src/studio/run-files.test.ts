import { describe, expect, it } from 'vitest';
import { decodeGenome, encodeGenome, parseExperimentConfig, resolveExperiment, resultFileSchema, runEpisode, type Genome } from '@crowdanim/core/sim';
import { bestFile, resultFileOf, type BestSource } from './run-files';
import { readResultFile } from './opened-result';

const config = parseExperimentConfig({ skeleton: 'walker-v1', population: 8, generations: 2, episodeSeconds: 2, seed: 3 });
const genome: Genome = new Float32Array(resolveExperiment(config).layout.genomeLength).map((_, i) => Math.sin(i) * 0.3);
const episode = runEpisode(config, genome);
const best = { genome: encodeGenome(genome), fitness: episode.fitness, terms: episode.terms, generation: 1 };
const source: BestSource = {
  config,
  best,
  history: [{ generation: 0, best: best.fitness, mean: 0, std: 1, diversity: 0.5, evaluations: 8 }],
  top: [best],
  clip: episode.clip,
  gait: null,
  name: 'crowdanim-studio-walker-v1-seed3',
};

describe('the files of the best', () => {
  it('writes a run result that core reads back and the studio opens again', async () => {
    const file = await bestFile('result', source);
    expect(file.filename).toBe('crowdanim-studio-walker-v1-seed3-result.json');
    const text = await file.blob.text();
    expect(resultFileSchema.parse(JSON.parse(text))).toMatchObject({ format: 'crowdanim-batch-result', version: 1, best: { genome: best.genome } });
    const read = readResultFile(text, file.filename);
    if ('error' in read) throw new Error(read.error);
    expect(read.config).toEqual(config);
    expect(runEpisode(read.config, decodeGenome(read.result.best.genome)).fitness).toBe(best.fitness);
    expect(resultFileOf(source).top).toHaveLength(1);
  });

  it('gives the genome and clip bytes as they are, and the animation files', async () => {
    expect(new Uint8Array(await (await bestFile('genome', source)).blob.arrayBuffer())).toEqual(new Uint8Array(genome.buffer));
    expect(new Uint8Array(await (await bestFile('clip', source)).blob.arrayBuffer())).toEqual(episode.clip);
    const gltf = JSON.parse(await (await bestFile('gltf', source)).blob.text()) as { skins: unknown[]; animations: { name: string }[] };
    expect(gltf.skins).toHaveLength(1);
    expect(gltf.animations[0]!.name).toBe('whole');
    expect(await (await bestFile('bvh', source)).blob.text()).toMatch(/^HIERARCHY/);
    const bones = JSON.parse(await (await bestFile('dragonbones', source)).blob.text()) as { armature: { bone: unknown[] }[] };
    expect(bones.armature[0]!.bone.length).toBeGreaterThanOrEqual(5);
    expect((await bestFile('dragonbones', source)).filename).toBe('crowdanim-studio-walker-v1-seed3_ske.json');
  });

  it('says what is wrong with a file that is not a run result', () => {
    expect(readResultFile('{', 'x.json')).toMatchObject({ error: expect.stringMatching(/^x\.json is not JSON/) });
    expect(readResultFile('{"format":"other"}', 'x.json')).toMatchObject({ error: expect.stringMatching(/not a run result: format: not a run result file/) });
    const empty = JSON.stringify({ ...resultFileOf(source), best: null });
    expect(readResultFile(empty, 'e.json')).toMatchObject({ error: 'e.json has no best solution (the run ended before its first generation)' });
    const bad = JSON.stringify({ ...resultFileOf(source), config: { population: -1 } });
    expect(readResultFile(bad, 'b.json')).toMatchObject({ error: expect.stringMatching(/^b\.json: its config is not valid/) });
  });
});
