// Headless Chromium (the Debian package) driven by playwright-core, with the flags this kind of
// closed-network, root-run machine needs; WebGL through SwiftShader.

import fs from 'node:fs';
import {requireDashboard} from './harness.mjs';

const {chromium} = requireDashboard('playwright-core');

export const chromiumPath = process.env.SOT_CHROMIUM || '/usr/bin/chromium';

export async function launch() {
  if (!fs.existsSync(chromiumPath)) throw new Error(`no Chromium at ${chromiumPath} (make deps installs it)`);
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
      '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
      '--disable-sync'],
  });
}

// Console errors and uncaught exceptions of a page, as text.
export function watchErrors(page) {
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`exception: ${e.message}`));
  return errors;
}
