// Headless Chromium (Debian's /usr/bin/chromium) driven by playwright-core, for the tests of the
// package in a real browser. Serves the repository root on a free local port.
import { chromium } from "playwright-core";
import { fileURLToPath } from "node:url";
import { startServer } from "../../scripts/serve.mjs";

export const CHROMIUM_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-dev-shm-usage",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

/** Opens tests/js/blank.html; returns { page, errors, close }. `errors` collects console errors. */
export async function openPage() {
  const root = fileURLToPath(new URL("../../", import.meta.url));
  const server = await startServer({ root });
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: CHROMIUM_FLAGS,
  });
  const page = await browser.newPage();
  const errors = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(server.url + "tests/js/blank.html");
  return {
    page,
    errors,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}
