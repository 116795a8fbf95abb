name: test
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
          cache: npm
      - run: npm ci
      # The reference images were made with Chromium's SwiftShader; GitHub's runners ship Google Chrome,
      # which the tests find on their own (see tests/browser/harness.js, findBrowser).
      - run: npm test
      - uses: actions/upload-artifact@v4
        if: failure()
        with:
          name: test-output
          path: test-output/
