import { defineConfig } from 'vitest/config';
import { nodePackageTests } from '../../vitest.shared.js';

export default defineConfig({ test: nodePackageTests });
