name: test
# Every push and pull request, and pages.yml before it deploys (workflow_call: one definition of the tests).
on:
  push:
  pull_request:
  workflow_call:
permissions:
  contents: read
jobs:
  test:
    runs-on: ubuntu-latest
    # The browser is pinned in package-lock.json (@sparticuz/chromium, tests/browser/pinned-browser.js), so
    # nothing comes from the image's package manager; the job runs in the Debian 12 image with Node 20 that
    # the project's own machines match (as root, as .ci/run expects).
    container:
      image: node:20-bookworm
      # Docker's default /dev/shm is 64 MB, which headless Chromium can run out of.
      options: --shm-size=1g
    steps:
      - uses: actions/checkout@v4
      # npm's cache is ~/.npm; in a container job HOME is /github/home for this action and for npm alike.
      - uses: actions/cache@v4
        with:
          path: ~/.npm
          key: npm-node20-bookworm-${{ hashFiles('package-lock.json') }}
          restore-keys: npm-node20-bookworm-
      # `npm ci` and `npm test`.
      - run: .ci/run
      - uses: actions/upload-artifact@v4
        if: failure()
        with:
          name: test-output
          path: test-output/
          if-no-files-found: ignore
