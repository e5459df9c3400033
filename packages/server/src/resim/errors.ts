/** The job ran longer than the pool's time limit; its worker was terminated and replaced. */
export class ResimTimeoutError extends Error {
  override readonly name = 'ResimTimeoutError';
}

/** The queue is full: too many uploads at once. */
export class ResimBusyError extends Error {
  override readonly name = 'ResimBusyError';
}

/** Core refused the job (its message says why). */
export class ResimRejectedError extends Error {
  override readonly name = 'ResimRejectedError';
}

/** The worker died or the pool is closed. */
export class ResimFailedError extends Error {
  override readonly name = 'ResimFailedError';
}
