import { describe, expect, it } from 'vitest';
import { loadSettings, SettingsError } from './env.js';
import { DEFAULT_DB_FILE } from './paths.js';

describe('loadSettings', () => {
  it('has the documented defaults', () => {
    const s = loadSettings({});
    expect(s).toMatchObject({
      port: 3000,
      host: '127.0.0.1',
      dbFile: DEFAULT_DB_FILE,
      targetVotes: 10,
      leaseSeconds: 600,
      assignment: 'fewest',
      rateLimits: { windowMs: 60_000, perIp: 1200, perRater: 600, raterCreation: 30, upload: 60 },
      bodyLimitBytes: 3 * 1024 * 1024,
      resim: { workers: 1, timeoutMs: 10_000, maxQueue: 32 },
      corsOrigins: [],
      trustProxy: false,
      loadDemo: true,
      simulation: false,
      logLevel: 'info',
    });
    expect(DEFAULT_DB_FILE).toMatch(/data[\\/]crowdanim\.db$/);
  });

  it('reads every variable', () => {
    const s = loadSettings({
      PORT: '0',
      HOST: '0.0.0.0',
      CROWDANIM_DB: ':memory:',
      CROWDANIM_TARGET_VOTES: '5',
      CROWDANIM_LEASE_S: '30',
      CROWDANIM_ASSIGNMENT: 'active',
      CROWDANIM_RATE_WINDOW_S: '10',
      CROWDANIM_RATE_IP: '0',
      CROWDANIM_RATE_RATER: '7',
      CROWDANIM_RATE_RATER_CREATION: '8',
      CROWDANIM_RATE_UPLOAD: '9',
      CROWDANIM_BODY_LIMIT_KB: '100',
      CROWDANIM_RESIM_WORKERS: '2',
      CROWDANIM_RESIM_TIMEOUT_MS: '500',
      CROWDANIM_RESIM_QUEUE: '3',
      CROWDANIM_CORS_ORIGINS: 'https://a.example, http://localhost:5173',
      CROWDANIM_TRUST_PROXY: '1',
      CROWDANIM_CLIENT_DIR: '/srv/client',
      CROWDANIM_DEMO: '0',
      CROWDANIM_SIMULATION: '1',
      CROWDANIM_LOG_LEVEL: 'warn',
      CROWDANIM_SHUTDOWN_TIMEOUT_MS: '1000',
      CROWDANIM_GOLD_RATE: '0.25',
      CROWDANIM_PAIR_SHARE: '0.75',
      CROWDANIM_GLITCH_FLAGS: '2',
      CROWDANIM_RELIABILITY_THRESHOLD: '.7',
      CROWDANIM_REFIT_S: '0',
      CROWDANIM_ADMIN_TOKEN: 'an-admin-token-of-some-length',
      CROWDANIM_CRITIC_RETRAIN_RATINGS: '0',
      CROWDANIM_CRITIC_RETRAIN_MIN_S: '5',
      CROWDANIM_CRITIC_MIN_SOLUTIONS: '8',
      CROWDANIM_CRITIC_MIN_VOTES: '1',
    });
    expect(s).toEqual({
      port: 0,
      host: '0.0.0.0',
      dbFile: ':memory:',
      targetVotes: 5,
      leaseSeconds: 30,
      assignment: 'active',
      rateLimits: { windowMs: 10_000, perIp: 0, perRater: 7, raterCreation: 8, upload: 9 },
      bodyLimitBytes: 100 * 1024,
      resim: { workers: 2, timeoutMs: 500, maxQueue: 3 },
      corsOrigins: ['https://a.example', 'http://localhost:5173'],
      trustProxy: 1,
      clientDir: '/srv/client',
      loadDemo: false,
      simulation: true,
      logLevel: 'warn',
      shutdownTimeoutMs: 1000,
      goldRate: 0.25,
      pairShare: 0.75,
      glitchThreshold: 2,
      reliabilityThreshold: 0.7,
      refitSeconds: 0,
      adminToken: 'an-admin-token-of-some-length',
      criticRetrain: { everyRatings: 0, minSolutions: 8, minVotes: 1, minIntervalSeconds: 5 },
    });
  });

  it('takes --db over CROWDANIM_DB, relative to where the command was started', () => {
    expect(loadSettings({ CROWDANIM_DB: '/a.db' }, ['--db', '/b.db']).dbFile).toBe('/b.db');
    expect(loadSettings({ INIT_CWD: '/home/me' }, ['--db=x/c.db']).dbFile).toBe('/home/me/x/c.db');
    expect(loadSettings({ INIT_CWD: '/home/me', CROWDANIM_DB: 'd.db' }).dbFile).toBe('/home/me/d.db');
  });

  it('keeps a postgres:// or postgresql:// CROWDANIM_DB as a URL (PostgreSQL), and reads CROWDANIM_REDIS_URL', () => {
    expect(loadSettings({ CROWDANIM_DB: 'postgres://crowd:secret@db.internal:5432/crowd' }).dbFile).toBe('postgres://crowd:secret@db.internal:5432/crowd');
    expect(loadSettings({}, ['--db', 'postgresql://db/crowd']).dbFile).toBe('postgresql://db/crowd');
    expect(loadSettings({ CROWDANIM_DB: 'postgres.db', INIT_CWD: '/srv' }).dbFile).toBe('/srv/postgres.db');
    expect(loadSettings({ CROWDANIM_REDIS_URL: 'redis://127.0.0.1:6379' }).redisUrl).toBe('redis://127.0.0.1:6379');
    expect(loadSettings({}).redisUrl).toBeUndefined();
    expect(() => loadSettings({ CROWDANIM_REDIS_URL: 'http://x' })).toThrow(/CROWDANIM_REDIS_URL="http:\/\/x": must be a redis/);
  });

  it('names each bad variable', () => {
    const bad = (env: Record<string, string>, needle: string) => {
      expect(() => loadSettings(env)).toThrow(SettingsError);
      expect(() => loadSettings(env)).toThrow(needle);
    };
    bad({ PORT: 'eighty' }, 'PORT="eighty"');
    bad({ PORT: '70000' }, 'PORT');
    bad({ CROWDANIM_TARGET_VOTES: '0' }, 'CROWDANIM_TARGET_VOTES');
    bad({ CROWDANIM_LEASE_S: '1.5' }, 'CROWDANIM_LEASE_S');
    bad({ CROWDANIM_ASSIGNMENT: 'random' }, 'CROWDANIM_ASSIGNMENT');
    bad({ CROWDANIM_RATE_IP: '-1' }, 'CROWDANIM_RATE_IP');
    bad({ CROWDANIM_DEMO: 'maybe' }, 'CROWDANIM_DEMO');
    bad({ CROWDANIM_CORS_ORIGINS: 'not an origin' }, 'CROWDANIM_CORS_ORIGINS');
    bad({ CROWDANIM_LOG_LEVEL: 'loud' }, 'CROWDANIM_LOG_LEVEL');
    bad({ CROWDANIM_GOLD_RATE: '1.5' }, 'CROWDANIM_GOLD_RATE');
    bad({ CROWDANIM_GOLD_RATE: '10%' }, 'must be a number from 0 to 1');
    bad({ CROWDANIM_RELIABILITY_THRESHOLD: '-0.1' }, 'CROWDANIM_RELIABILITY_THRESHOLD');
    bad({ CROWDANIM_ADMIN_TOKEN: 'short' }, 'CROWDANIM_ADMIN_TOKEN');
  });

  it('rejects unknown arguments and --db without a file', () => {
    expect(() => loadSettings({}, ['--port', '1'])).toThrow('unknown argument "--port"');
    expect(() => loadSettings({}, ['--db'])).toThrow('--db needs a file name');
  });
});
