// ESLint flat config: typescript-eslint's recommended rules, type-aware where they catch real
// bugs here (promises left floating or misused in callbacks: the app is async throughout).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist*/**', 'node_modules/**', 'report/**', 'test-results/**', 'playwright-report/**', 'bench-results/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    files: ['**/*.ts'],
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
    rules: {
      '@typescript-eslint/no-floating-promises': 'error',
      '@typescript-eslint/no-misused-promises': ['error', { checksVoidReturn: { attributes: false } }],
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_', ignoreRestSiblings: true }],
      'no-empty': ['error', { allowEmptyCatch: true }],
    },
  },
  // replies of the embed protocol carry JSON values of any shape
  { files: ['tests/**/*.ts'], rules: { '@typescript-eslint/no-explicit-any': 'off' } },
  {
    files: ['**/*.mjs', '**/*.js'],
    languageOptions: {
      // Node scripts, and the page functions they hand to Playwright
      globals: Object.fromEntries(
        [
          'process',
          'console',
          'URL',
          'fetch',
          'setTimeout',
          'clearTimeout',
          'performance',
          'Buffer',
          'structuredClone',
          'window',
          'document',
          'self',
          'WebGL2RenderingContext',
        ].map((name) => [name, 'readonly']),
      ),
    },
    rules: {
      'no-empty': ['error', { allowEmptyCatch: true }],
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_', ignoreRestSiblings: true }],
    },
  },
  // the cross-engine smoke tier's page functions (run in the browser through its driver)
  {
    files: ['tests/engines/**/*.mjs'],
    languageOptions: {
      globals: Object.fromEntries(['Blob', 'File', 'DataTransfer', 'DragEvent', 'atob'].map((name) => [name, 'readonly'])),
    },
  },
);
