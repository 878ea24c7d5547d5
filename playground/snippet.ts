/** Attributes the page or the element itself adds that are not part of the scene. */
const SKIPPED = new Set(['tabindex', 'id', 'class', 'style']);

/**
 * The HTML that reproduces `element`: its attributes and its `<mirror-surface>` children.
 * `notes` are lines for what attributes cannot say (objects added from script).
 */
export function elementSnippet(element: Element, notes: readonly string[]): string {
  const lines = [`<${element.localName}${attributeText(element, '  ')}>`];
  for (const child of Array.from(element.children)) {
    if (child.localName === 'mirror-surface') lines.push(`  <mirror-surface${attributeText(child, '')}></mirror-surface>`);
  }
  for (const note of notes) lines.push(`  <!-- ${note} -->`);
  lines.push(`</${element.localName}>`);
  return lines.join('\n');
}

/** ` name="value"` pairs; with an indent, one per line (the element's own list reads better so). */
function attributeText(element: Element, indent: string): string {
  const parts: string[] = [];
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
