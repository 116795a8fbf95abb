// The browser every picture is compared under: an exact-version Chromium that ships inside an npm package
// (@sparticuz/chromium), so `npm ci` pins it with the rest of package-lock.json and no system package or
// download is needed. The package is made for AWS Lambda and unpacks itself into os.tmpdir(); here it is
// unpacked once into node_modules/.cache (one folder per package version), with the libraries it needs
// (NSS, NSPR, expat: the package's Amazon Linux set, which runs on any x86-64 glibc Linux), so a fresh
// machine needs nothing else. Text is set in DejaVu (the dejavu-fonts-ttf package, the version Debian 12
// ships) with Debian's rendering settings, and in no other font: every machine lays text out alike, and
// the labels over the picture in the reference images read as they did under Debian's own Chromium.
import { existsSync, mkdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const PACKAGE = '@sparticuz/chromium';

/** The file beside the reference images that names the browser they were made with. */
export const BROWSER_FILE = path.join(ROOT, 'tests/reference/BROWSER');

/** The package's folder (its "exports" hide package.json from require, so it is found from the entry). */
const packageDir = () => path.resolve(path.dirname(createRequire(import.meta.url).resolve(PACKAGE)), '..');

/** The pinned package's version, from its own package.json (null when it is not installed). */
export function pinnedVersion() {
  try {
    const manifest = path.join(packageDir(), 'package.json');
    return /** @type {{version: string}} */ (JSON.parse(readFileSync(manifest, 'utf8'))).version;
  } catch {
    return null;
  }
}

/** Where the pinned Chromium is unpacked: its binary, swiftshader, libraries and fonts. */
const unpackedDir = (version) => path.join(ROOT, 'node_modules/.cache', `chromium-${version}`);

/**
 * Whether this machine can run the pinned binary (it is built for Linux x86-64 only).
 */
export const canRunPinned = () => process.platform === 'linux' && process.arch === 'x64' && pinnedVersion() !== null;

/**
 * Unpacks the pinned Chromium (once per package version) and returns how to start it.
 * The package writes into os.tmpdir(), so TMPDIR points at a private folder while it unpacks; that
 * folder is renamed into place at the end, so a run that stops half-way, or two runs at once, never
 * leave a half-unpacked browser behind.
 * @returns {Promise<{executablePath: string, env: Record<string, string>}>}
 */
export async function pinnedBrowser() {
  const version = pinnedVersion();
  if (!version) throw new Error(`${PACKAGE} is not installed: run \`npm ci\``);
  const dir = unpackedDir(version);
  if (!existsSync(path.join(dir, 'chromium'))) {
    const staging = `${dir}.${process.pid}`;
    rmSync(staging, { recursive: true, force: true });
    mkdirSync(staging, { recursive: true });
    const { inflate } = await import(PACKAGE);
    const bin = path.join(packageDir(), 'bin');
    const saved = process.env.TMPDIR;
    process.env.TMPDIR = staging;
    try {
      // inflate() reads tmpdir() before its first await, so all four may start together.
      await Promise.all(['chromium.br', 'swiftshader.tar.br', 'al2023.tar.br'].map((f) => inflate(path.join(bin, f))));
    } finally {
      if (saved === undefined) delete process.env.TMPDIR;
      else process.env.TMPDIR = saved;
    }
    try {
      renameSync(staging, dir);
    } catch (error) {
      // Another run unpacked it first: use theirs.
      rmSync(staging, { recursive: true, force: true });
      if (!existsSync(path.join(dir, 'chromium'))) throw error;
    }
  }
  return {
    executablePath: path.join(dir, 'chromium'),
    env: {
      LD_LIBRARY_PATH: [path.join(dir, 'al2023/lib'), process.env.LD_LIBRARY_PATH].filter(Boolean).join(':'),
      FONTCONFIG_FILE: writeFontConfig(dir),
    },
  };
}

/**
 * A fontconfig file that knows only DejaVu, with Debian 12's settings for it (/etc/fonts/conf.d: slight
 * hinting, grey antialiasing, the default LCD filter, DejaVu's own rules, the generic families, sans-serif last).
 * @param {string} dir where to write it
 * @returns {string} its path
 */
function writeFontConfig(dir) {
  const fonts = path.dirname(createRequire(import.meta.url).resolve('dejavu-fonts-ttf/package.json'));
  const rules = ['20-unhint-small-dejavu-sans', '20-unhint-small-dejavu-sans-mono', '20-unhint-small-dejavu-serif',
    '57-dejavu-sans', '57-dejavu-sans-mono', '57-dejavu-serif'];
  const generic = (family, font) => `  <alias><family>${family}</family><prefer><family>${font}</family></prefer></alias>`;
  const file = path.join(dir, 'fonts.conf');
  // Written beside and renamed, so a browser another run starts at the same moment never reads half a file.
  const written = `${file}.${process.pid}`;
  writeFileSync(written, [
    '<?xml version="1.0"?>',
    '<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">',
    '<fontconfig>',
    `  <dir>${path.join(fonts, 'ttf')}</dir>`,
    `  <cachedir>${path.join(dir, 'fonts-cache')}</cachedir>`,
    '  <match target="pattern"><edit name="hintstyle" mode="append"><const>hintslight</const></edit></match>',
    '  <match target="pattern"><edit name="antialias" mode="append"><bool>true</bool></edit></match>',
    '  <match target="pattern"><edit name="lcdfilter" mode="append"><const>lcddefault</const></edit></match>',
    ...rules.map((rule) => `  <include ignore_missing="no">${path.join(fonts, 'fontconfig', `${rule}.conf`)}</include>`),
    generic('sans-serif', 'DejaVu Sans'), generic('serif', 'DejaVu Serif'), generic('monospace', 'DejaVu Sans Mono'),
    generic('sans', 'DejaVu Sans'), generic('system-ui', 'DejaVu Sans'),
    // Debian's 49-sansserif.conf: a family named without a generic one falls back to sans-serif.
    '  <match target="pattern">',
    ...['sans-serif', 'serif', 'monospace'].map((family) => `    <test qual="all" name="family" compare="not_eq"><string>${family}</string></test>`),
    '    <edit name="family" mode="append_last"><string>sans-serif</string></edit>',
    '  </match>',
    '</fontconfig>',
    '',
  ].join('\n'));
  renameSync(written, file);
  return file;
}

/** The browser version the reference images were made with (the first line of tests/reference/BROWSER). */
export const recordedBrowser = () => readFileSync(BROWSER_FILE, 'utf8').split('\n')[0].trim();
