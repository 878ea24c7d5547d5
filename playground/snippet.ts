import { version } from '../package.json';

/** Attributes the page or the element itself adds that are not part of the scene (the size is written from the box). */
const SKIPPED = new Set(['tabindex', 'id', 'class', 'style']);

/** Where a pasted snippet loads the package from: the no-build bundle of this version. */
export const BUNDLE_URL = `https://unpkg.com/planar-mirror@${version}/dist/planar-mirror.bundle.js`;

/** The package's exports a script line may use, imported by the snippet's script when it does. */
const EXPORTS = ['Box', 'Sphere', 'Quad', 'Teapot', 'Mesh', 'loadOBJ', 'loadGLTF', 'loadTexture'];

/**
 * The HTML that reproduces `element`: its size (of its canvas, the image), its attributes, its
 * `<mirror-surface>` children and, for what attributes cannot say (objects added from script,
 * materials), a module script of `statements` that run with `element` defined, so that the
 * snippet pasted into a page draws the same image.
 */
export function elementSnippet(element: Element, statements: readonly string[]): string {
  const canvas = element.shadowRoot?.querySelector('canvas');
  const size = canvas ? `style="width: ${canvas.clientWidth}px; height: ${canvas.clientHeight}px"` : '';
  const lines = [`<${element.localName}${attributeText(element, '  ', size)}>`];
  for (const child of Array.from(element.children)) {
    if (child.localName === 'mirror-surface') lines.push(`  <mirror-surface${attributeText(child, '', '')}></mirror-surface>`);
  }
  lines.push(`</${element.localName}>`);
  if (statements.length > 0) {
    const used = EXPORTS.filter((name) => statements.some((line) => new RegExp(`\\b${name}\\b`).test(line)));
    lines.push('<script type="module">');
    if (used.length > 0) lines.push(`  import { ${used.join(', ')} } from '${BUNDLE_URL}';`);
    lines.push(`  const element = document.querySelector('${element.localName}');`);
    for (const statement of statements) lines.push(`  ${statement}`);
    lines.push('  element.requestRender();', '</script>');
  }
  return lines.join('\n');
}

/** ` name="value"` pairs (`first` before them); with an indent, one per line (the element's own list reads better so). */
function attributeText(element: Element, indent: string, first: string): string {
  const parts: string[] = first ? [first] : [];
  for (const attribute of Array.from(element.attributes)) {
    if (SKIPPED.has(attribute.name)) continue;
    parts.push(attribute.value === '' ? attribute.name : `${attribute.name}="${escapeAttribute(attribute.value)}"`);
  }
  if (parts.length === 0) return '';
  if (indent === '' || parts.length <= 2) return ' ' + parts.join(' ');
  return '\n' + parts.map((p) => indent + p).join('\n');
}

function escapeAttribute(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** Copies text to the clipboard; falls back to a hidden textarea and execCommand. */
export async function copyText(text: string): Promise<void> {
  if (navigator.clipboard && window.isSecureContext) {
    try {
      await navigator.clipboard.writeText(text);
      return;
    } catch {
      // Permission refused: fall through to the old way.
    }
  }
  const area = document.createElement('textarea');
  area.value = text;
  area.setAttribute('readonly', '');
  area.style.position = 'fixed';
  area.style.opacity = '0';
  document.body.append(area);
  area.select();
  const ok = document.execCommand('copy');
  area.remove();
  if (!ok) throw new Error('the browser refused to copy; select the snippet and copy it by hand');
}
