// Starts Debian's headless Chromium through playwright-core for the page checks of this folder
// (check_report.mjs, check_view.mjs), or exits 1 saying what is missing.
// Chromium: $IMPNAV_CHROMIUM or /usr/bin/chromium (scripts/setup.sh installs it and, with
// `npm ci` in this folder, playwright-core, which drives it over the DevTools protocol).
// Playwright starts it with a new empty profile of its own.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// `tool` names the caller in messages; `extraArgs` are added to the flags every check needs
// (headless, no sandbox, nothing fetched or updated in the background).
export async function launchChromium(tool, extraArgs) {
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    const here = path.dirname(fileURLToPath(import.meta.url));
    console.error(`${tool}: playwright-core is not installed in ${here} ` +
                  `(run scripts/setup.sh, or 'npm ci' there): ${e.message}`);
    process.exit(1);
  }
  const executablePath = process.env.IMPNAV_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(executablePath)) {
    console.error(`${tool}: ${executablePath} not found (scripts/setup.sh installs Debian's ` +
                  'chromium)');
    process.exit(1);
  }
  return chromium.launch({
    executablePath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', ...extraArgs],
  });
}
