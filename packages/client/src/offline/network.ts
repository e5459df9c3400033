import { ApiError } from '../api/client';

/** Whether a call failed for want of a network (no answer at all), not because the server refused it. */
export const isNetworkFailure = (error: unknown): boolean => (error instanceof ApiError && error.code === 'network') || error instanceof TypeError;
