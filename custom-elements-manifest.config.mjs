// @custom-elements-manifest/analyzer: custom-elements.json for <planar-mirror> and <mirror-surface>.
// Attributes come from the @attr tags on the element classes: they are observed by hand
// (static observedAttributes), not declared with lit's @property, so nothing else finds them.

import { posix } from 'node:path';

const ELEMENT_MODULES = ['src/element/planar-mirror-element.ts', 'src/element/mirror-surface-element.ts'];
const DEFINE_MODULE = 'src/define.ts';

/** kebab-case attribute name to camelCase property name: 'shadow-map-size' -> 'shadowMapSize'. */
const camelCase = (name) => name.replace(/-([a-z])/g, (_, letter) => letter.toUpperCase());

/**
 * Module paths as published, from the package root: src/x.ts (not in the package) -> dist/x.js;
 * a re-export's './x.js' is resolved against the module that re-exports it.
 */
function publishedPath(path, from) {
  const resolved = path.startsWith('.') ? posix.join(posix.dirname(from), path) : path.replace(/^\//, '');
  const match = /^src\/(.*)\.[jt]s$/.exec(resolved);
  return match ? `dist/${match[1]}.js` : path;
}

function rewritePaths(value, from) {
  if (Array.isArray(value)) {
    for (const inner of value) rewritePaths(inner, from);
  } else if (value && typeof value === 'object') {
    for (const [key, inner] of Object.entries(value)) {
      if ((key === 'path' || key === 'module') && typeof inner === 'string') value[key] = publishedPath(inner, from);
      else rewritePaths(inner, from);
    }
  }
}

const planarMirrorManifest = {
  name: 'planar-mirror-manifest',
  packageLinkPhase({ customElementsManifest }) {
    const elements = [];
    for (const mod of customElementsManifest.modules) {
      for (const declaration of mod.declarations ?? []) {
        if (!declaration.customElement) continue;
        elements.push({ tagName: declaration.tagName, name: declaration.name, module: mod.path });
        // The analyzer reads `this.scene.onChange = ...` in the constructor as a field of the element.
        declaration.members = (declaration.members ?? []).filter((m) => !(m.kind === 'field' && m.name === 'onChange'));
        // The stand-in base class (for loading in Node) is HTMLElement in a browser.
        if (declaration.superclass?.name === 'ElementBase') declaration.superclass = { name: 'HTMLElement', package: 'global:' };
        // Link each attribute and the property of the same meaning.
        for (const attribute of declaration.attributes ?? []) {
          const field = declaration.members.find((m) => m.kind === 'field' && m.name === camelCase(attribute.name));
          if (!field) continue;
          attribute.fieldName = field.name;
          field.attribute = attribute.name;
        }
      }
    }
    // define.ts calls customElements.define(name, constructor) in a helper: name the real tags.
    const defineModule = customElementsManifest.modules.find((mod) => mod.path === DEFINE_MODULE);
    if (defineModule) {
      defineModule.exports = [
        ...(defineModule.exports ?? []).filter((e) => e.kind !== 'custom-element-definition'),
        ...elements.map(({ tagName, name, module }) => ({
          kind: 'custom-element-definition',
          name: tagName,
          declaration: { name, module },
        })),
      ];
    }
    for (const mod of customElementsManifest.modules) rewritePaths(mod, mod.path);
  },
};

export default {
  globs: ['src/index.ts', 'src/define.ts', ...ELEMENT_MODULES],
  outdir: '.',
  litelement: true,
  // package.json names the manifest itself ("customElements"); don't rewrite it during a build.
  packagejson: false,
  plugins: [planarMirrorManifest],
};
