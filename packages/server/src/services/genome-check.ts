import { base64ToBytes, type NetworkLayout } from '@crowdanim/core/schema';
import { unprocessable } from '../errors.js';

/**
 * Decodes an uploaded genome (base64 of little-endian float32) and checks it
 * fits the network and holds only finite values: 422 `invalid_genome`
 * otherwise. Returns the bytes (what is stored and re-simulated).
 */
export function checkGenome(base64: string, layout: NetworkLayout): Uint8Array {
  let bytes: Uint8Array;
  try {
    bytes = base64ToBytes(base64);
  } catch (error) {
    throw unprocessable('invalid_genome', `genome: ${(error as Error).message}`);
  }
  if (bytes.length % 4 !== 0) {
    throw unprocessable('invalid_genome', `genome: ${bytes.length} bytes is not a whole number of float32 values`);
  }
  const values = bytes.length / 4;
  if (values !== layout.genomeLength) {
    throw unprocessable(
      'invalid_genome',
      `genome: ${values} values but the network ${layout.sizes.join(':')} needs ${layout.genomeLength}`,
    );
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (let i = 0; i < values; i++) {
    const value = view.getFloat32(i * 4, true);
    if (!Number.isFinite(value)) throw unprocessable('invalid_genome', `genome: value ${i} is ${value}, not a finite number`);
  }
  return bytes;
}
