import { Redis } from 'ioredis';

/**
 * An ioredis client for BullMQ (which needs `maxRetriesPerRequest: null`).
 * Each Queue, QueueEvents and Worker gets its own: BullMQ blocks on some.
 */
export function redisClient(url: string): Redis {
  return new Redis(url, { maxRetriesPerRequest: null });
}

/** Resolves when Redis at `url` answers PING; rejects with a clear message if it cannot be reached within `timeoutMs`. */
export async function checkRedis(url: string, timeoutMs = 5000): Promise<void> {
  const client = new Redis(url, { maxRetriesPerRequest: 0, retryStrategy: () => null, connectTimeout: timeoutMs, lazyConnect: true });
  let lastError: NodeJS.ErrnoException | undefined;
  client.on('error', (error: NodeJS.ErrnoException) => (lastError = error));
  try {
    await client.connect();
    await client.ping();
  } catch (error) {
    const cause = lastError ?? (error as NodeJS.ErrnoException);
    throw new Error(`cannot reach Redis at ${url} (${cause.code ?? cause.message})`, { cause });
  } finally {
    client.disconnect();
  }
}
