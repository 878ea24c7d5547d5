// What every docs page shares, written once: the head's metadata and stylesheets, and the
// navigation (Vite's transformIndexHtml fills the `<!-- site-head -->` and `<!-- site-nav -->`
// markers of each page, in `npm start` and in the static build alike).

import type { Plugin } from 'vite';

/** The site's pages, in the navigation's order: path from the project root, and label. */
export const SITE_PAGES: readonly (readonly [path: string, label: string])[] = [
  ['site/getting-started.html', 'Getting started'],
  ['site/reference.html', 'Reference'],
  ['index.html', 'Playground'],
  ['site/tour.html', 'Technique tour'],
  ['site/examples.html', 'Examples'],
];

/** `to` relative to the folder of `from` (both project-root paths with `/`). */
function relative(from: string, to: string): string {
  const up = from.split('/').length - 1;
  return `${'../'.repeat(up) || './'}${to}`;
}

function head(page: string): string {
  return `<meta name="viewport" content="width=device-width, initial-scale=1" />
    <meta name="color-scheme" content="dark" />
    <link rel="icon" href="data:," />
    <link rel="stylesheet" href="${relative(page, 'playground/playground.css')}" />
    <link rel="stylesheet" href="${relative(page, 'site/site.css')}" />`;
}

function nav(page: string): string {
  const links = SITE_PAGES.map(([path, label]) => {
    const current = path === page ? ' aria-current="page"' : '';
    return `\n      <a href="${relative(page, path)}"${current}>${label}</a>`;
  }).join('');
  return `<nav class="site-nav" aria-label="Documentation">
      <span class="brand">planar-mirror</span>${links}
    </nav>`;
}

/** The Vite plugin that writes the shared head and navigation into each page. */
export function siteChrome(): Plugin {
  return {
    name: 'planar-mirror-site-chrome',
    transformIndexHtml: {
      order: 'pre',
      handler(html, context) {
        const page = context.path.replace(/^\//, '');
        if (!SITE_PAGES.some(([path]) => path === page)) return html;
        return html.replace('<!-- site-head -->', head(page)).replace('<!-- site-nav -->', nav(page));
      },
    },
  };
}
