/**
 * The ceiling for the server benchmark: a bare Express 5 app with helmet's
 * default headers and no database, validation, logging or logic, answering
 * the same two requests a rater makes (ask for a task, vote) with fixed JSON.
 * Prints "listening on URL" once it listens on PORT.
 */
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import express from 'express';
import helmet from 'helmet';

const app = express();
app.use(helmet());
app.post('/api/tasks', (_req, res) => {
  res.status(201).json({ taskId: 1, solutionId: 1, expiresAt: '2030-01-01T00:00:00.000Z' });
});
app.post('/api/tasks/:taskId/rating', (_req, res) => {
  res.status(201).json({ solutionId: 1, average: 0.5, votes: 2, good: true });
});

const server = createServer(app);
server.listen(Number(process.env.PORT ?? 0), '127.0.0.1', () => {
  process.stdout.write(`listening on http://127.0.0.1:${(server.address() as AddressInfo).port}\n`);
});
process.on('SIGTERM', () => server.close(() => process.exit(0)));
