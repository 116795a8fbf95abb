// puppeteer's postinstall would download its own Chrome; this project's machines have no internet, and the
// tests use the Chromium pinned through npm instead (tests/browser/pinned-browser.js).
module.exports = { skipDownload: true };
