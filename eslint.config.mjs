// ESLint (flat config): `npm run lint` over js/, www/, tests/js/,
// tests/browser/, tests/packaging/ and scripts/*.mjs. @eslint/js's
// recommended rules; globals per environment: the page (www/) runs in
// browsers and its Web Workers with uPlot loaded as a classic script; js/
// runs in browsers, workers and Node; the tests and scripts run in Node.
import js from "@eslint/js";
import globals from "globals";

export default [
  {
    ignores: [
      "pkg/**",
      "pkg-node/**",
      "www/pkflutter/**",
      "www/pkg/**",
      "www/examples/**",
      "www/vendor/**",
      "target/**",
      "node_modules/**",
      "test-artifacts/**",
      "js/api.cjs", // generated from js/api.mjs
    ],
  },
  js.configs.recommended,
  {
    languageOptions: { ecmaVersion: 2024, sourceType: "module" },
    linterOptions: { reportUnusedDisableDirectives: "error" },
    rules: {
      "no-unused-vars": [
        "error",
        { argsIgnorePattern: "^_", varsIgnorePattern: "^_", caughtErrors: "none", ignoreRestSiblings: true },
      ],
      eqeqeq: ["error", "always", { null: "ignore" }],
      "prefer-const": "error",
      "no-var": "error",
    },
  },
  {
    files: ["**/*.cjs"],
    languageOptions: { sourceType: "commonjs", globals: { ...globals.node } },
  },
  {
    // the package's layer: browsers, workers and Node alike
    files: ["js/**/*.mjs"],
    languageOptions: { globals: { ...globals.browser, ...globals.worker, ...globals.node } },
  },
  {
    files: ["www/**/*.js", "www/**/*.mjs"],
    languageOptions: { globals: { ...globals.browser, ...globals.worker, uPlot: "readonly" } },
  },
  {
    files: ["tests/**/*.mjs", "tests/**/*.js", "scripts/**/*.mjs"],
    languageOptions: { globals: { ...globals.node } },
  },
  {
    // pages the browser tests load, and the functions they evaluate in them
    files: ["tests/js/browser-page/**", "tests/js/browser.test.mjs", "tests/browser/**"],
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
  },
];
