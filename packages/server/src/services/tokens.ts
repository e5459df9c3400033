import { createHash, randomBytes } from 'node:crypto';

/** Bearer tokens: 32 random bytes (256 bits), base64url. Only their SHA-256 is stored. */
export const TOKEN_BYTES = 32;
const TOKEN_PATTERN = /^[A-Za-z0-9_-]{43}$/;

export function newToken(): string {
  return randomBytes(TOKEN_BYTES).toString('base64url');
}

export function hashToken(token: string): Buffer {
  return createHash('sha256').update(token, 'utf8').digest();
}

/** Whether a string has the shape of a token (a cheap check before hashing). */
export function looksLikeToken(token: string): boolean {
  return TOKEN_PATTERN.test(token);
}
