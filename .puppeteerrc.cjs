// puppeteer's postinstall would download its own Chrome; this project's machines have no internet
// and use a system Chromium instead (see findBrowser() in tests/browser/harness.js for how one is found).
module.exports = { skipDownload: true };
