/**
 * The command that serves the browser tests (playwright.config.ts's webServer). `--bypass-lock`:
 * Vite 8 refuses a second dev server of one project (its command lock), which would stop
 * `npm test` while `npm start` runs; the strict port already keeps test servers apart.
 */
export function testServerCommand(port: number): string {
  return `npx vite --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`;
}
