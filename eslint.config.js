// ESLint (flat config): the recommended rules, a few more that catch real bugs in this code, and the
// documented line length. `npm run lint` runs it with --max-warnings 0; `npm test` runs that first.
import js from '@eslint/js';
import globals from 'globals';
import stylistic from '@stylistic/eslint-plugin';

export default [
  { ignores: ['dist/', 'node_modules/', 'test-output/', 'bench-output/'] },
  js.configs.recommended,
  {
    files: ['**/*.js', '**/*.cjs'],
    languageOptions: { ecmaVersion: 2025, sourceType: 'module', globals: { ...globals.browser } },
    plugins: { '@stylistic': stylistic },
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules: {
      'no-unused-vars': ['error', { args: 'after-used', argsIgnorePattern: '^_', caughtErrors: 'none' }],
      eqeqeq: ['error', 'always', { null: 'ignore' }], // `== null` is the one loose comparison, for null or undefined
      'no-self-compare': 'error', // x !== x for NaN: use Number.isNaN
      'no-unmodified-loop-condition': 'error',
      'no-template-curly-in-string': 'error', // '${x}' in quotes where a template literal was meant
      'array-callback-return': 'error', // a map() callback that forgets to return
      'no-promise-executor-return': 'error',
      'no-constructor-return': 'error',
      'prefer-const': 'error',
      'no-var': 'error',
      // Lines up to 140 characters. A long string, template literal or URL may run past: split, a message
      // or a selector can no longer be found with grep.
      '@stylistic/max-len': ['error', {
        code: 140, ignoreStrings: true, ignoreTemplateLiterals: true, ignoreUrls: true, ignoreRegExpLiterals: true,
      }],
    },
  },
  {
    // The wiring reads top to bottom: nothing in the shell or the app is used above its declaration, not
    // even inside a closure that runs later (an order that works by accident breaks when code moves).
    files: ['src/main.js', 'src/app/**/*.js'],
    rules: { 'no-use-before-define': ['error', { functions: true, classes: true, variables: true }] },
  },
  {
    files: ['tests/**/*.js', '*.config.js', '**/*.cjs'],
    languageOptions: { globals: { ...globals.node, ...globals.browser } },
  },
  { files: ['**/*.cjs'], languageOptions: { sourceType: 'commonjs' } },
];
