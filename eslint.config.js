// ESLint (typescript-eslint, type-aware): a small rule set the code meets, run by `pnpm lint` and the test command.
// Each rule guards against a mistake this project can make:
//   no-floating-promises   an unawaited promise loses its error (worker messages, HTTP handlers, timers)
//   no-explicit-any        `any` switches the type checker off; unknown plus zod is the rule at boundaries
//   Math.random            randomness in core comes from an injected Rng (determinism); only rng/builtin.ts wraps Math.random
//   rules-of-hooks         a hook called conditionally breaks React's state (the client); exhaustive-deps only warns
import reactHooks from 'eslint-plugin-react-hooks';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    // Root config files are not in any package's project.
    ignores: ['*.ts', 'packages/core/src/globals.d.ts', '**/node_modules/**', '**/dist/**', '**/coverage/**', 'e2e/artifacts/**', 'e2e/test-results/**', 'test-results/**', '**/*.js', '**/*.mjs', '**/*.cjs'],
  },
  {
    files: ['**/*.ts', '**/*.tsx'],
    languageOptions: {
      parser: tseslint.parser,
      // Each package's own project (its lib and types); core's tests, benches and scripts are in its test project.
      parserOptions: {
        project: ['packages/client/tsconfig.json', 'packages/core/tsconfig.test.json', 'packages/server/tsconfig.json', 'packages/worker/tsconfig.json', 'e2e/tsconfig.json'],
        tsconfigRootDir: import.meta.dirname,
      },
    },
    plugins: { '@typescript-eslint': tseslint.plugin },
    rules: {
      '@typescript-eslint/no-floating-promises': 'error',
      '@typescript-eslint/no-explicit-any': 'error',
      'no-restricted-properties': ['error', { object: 'Math', property: 'random', message: 'randomness comes from an injected Rng (core/src/rng); only core/src/rng/builtin.ts wraps Math.random' }],
    },
  },
  {
    files: ['packages/client/**/*.tsx', 'packages/client/**/*.ts'],
    plugins: { 'react-hooks': reactHooks },
    rules: { 'react-hooks/rules-of-hooks': 'error', 'react-hooks/exhaustive-deps': 'warn' },
  },
  {
    files: ['packages/core/src/rng/builtin.ts'],
    rules: { 'no-restricted-properties': 'off' },
  },
);
