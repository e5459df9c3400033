// @crowdanim/server: the crowd server as a library (main.ts is the command).
export { createApp, type AppOptions, type CrowdApp } from './http/app.js';
export { openDatabase, type Db } from './db/open.js';
export { migrate, loadMigrations } from './db/migrate.js';
export { ResimPool, type ResimPoolOptions } from './resim/pool.js';
export { loadSettings, SettingsError, type Settings } from './config/env.js';
export { startServer, type RunningServer } from './server.js';
export { loadDemoSet, readDemoSet } from './demo/load.js';
