import { base64ToBytes, bytesToGenome, checkGenome, type NetworkLayout } from '@crowdanim/core/schema';
import { unprocessable } from '../errors.js';

/**
 * Decodes an uploaded genome (base64 of little-endian float32) and holds it
 * to core's one genome check (it fits the network, every value finite):
 * 422 `invalid_genome` otherwise, with core's reason. Returns the bytes
 * (what is stored and re-simulated).
 */
export function checkUploadedGenome(base64: string, layout: NetworkLayout): Uint8Array {
  try {
    const bytes = base64ToBytes(base64);
    checkGenome(bytesToGenome(bytes), layout);
    return bytes;
  } catch (error) {
    throw unprocessable('invalid_genome', `genome: ${(error as Error).message}`);
  }
}
