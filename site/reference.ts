import '../src/index';
import manifest from 'virtual:planar-mirror-manifest';
import { byId } from './docs-page';
import type { Declaration, Documented, Member, Module } from './manifest-types';

// The reference page: each custom element of custom-elements.json as tables of attributes,
// properties, methods, events, slots, CSS parts and CSS custom properties. Built with DOM calls
// and textContent only: the manifest's text is never parsed as HTML.

type Cell = string | Node[] | null;

function element<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, className?: string): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

function code(text: string): HTMLElement {
  return element('code', text);
}

/** Doc-comment text: `backticks` and {@link Name} become code, the rest stays text. */
function prose(text: string | undefined): Node[] {
  if (!text) return [];
  const nodes: Node[] = [];
  const pattern = /`([^`]+)`|\{@link\s+([^}\s]+)[^}]*\}/g;
  let last = 0;
  for (let match = pattern.exec(text); match; match = pattern.exec(text)) {
    if (match.index > last) nodes.push(document.createTextNode(text.slice(last, match.index)));
    nodes.push(code(match[1] ?? match[2]));
    last = match.index + match[0].length;
  }
  if (last < text.length) nodes.push(document.createTextNode(text.slice(last)));
  return nodes;
}

function describe(item: Documented): Node[] {
  const nodes = prose(item.description ?? item.summary);
  if (item.deprecated) nodes.unshift(element('strong', 'Deprecated. '));
  return nodes;
}

/** A table, or nothing when there are no rows. `key` tags each row (data-name) for tests and links. */
function table(caption: string, headers: string[], rows: { key: string; cells: Cell[] }[], id: string): HTMLElement | null {
  if (rows.length === 0) return null;
  const section = element('section');
  const heading = element('h3', caption);
  heading.id = id;
  const wrap = element('div', undefined, 'table-wrap');
  const tableNode = element('table');
  const head = tableNode.createTHead().insertRow();
  for (const header of headers) head.append(element('th', header));
  const body = tableNode.createTBody();
  for (const { key, cells } of rows) {
    const row = body.insertRow();
    row.dataset.name = key;
    for (const cell of cells) {
      const td = row.insertCell();
      if (typeof cell === 'string') td.append(code(cell));
      else if (cell) td.append(...cell);
    }
  }
  wrap.append(tableNode);
  section.append(heading, wrap);
  return section;
}

const isPublic = (member: Member): boolean => !member.static && (member.privacy ?? 'public') === 'public' && !member.name.startsWith('#');

function signature(member: Member): string {
  const params = (member.parameters ?? []).map((p) => `${p.name}${p.optional || p.default !== undefined ? '?' : ''}${p.type ? `: ${p.type.text}` : ''}`);
  return `${member.name}(${params.join(', ')})${member.return?.type ? `: ${member.return.type.text}` : ''}`;
}

function renderElement(declaration: Declaration, module: Module): HTMLElement {
  const tag = declaration.tagName!;
  const section = element('section');
  section.id = tag;
  section.dataset.tag = tag;
  const title = element('h2');
  title.append(code(`<${tag}>`), document.createTextNode(` · ${declaration.name}`));
  const intro = element('p');
  intro.append(...describe(declaration));
  const from = element('p', undefined, 'note');
  from.append(document.createTextNode('Class '), code(declaration.name), document.createTextNode(', defined in '), code(module.path), document.createTextNode(', exported from '), code("'planar-mirror'"), document.createTextNode('.'));
  section.append(title, intro, from);

  const members = (declaration.members ?? []).filter(isPublic);
  const fields = members.filter((m) => m.kind === 'field');
  const methods = members.filter((m) => m.kind === 'method');
  const parts = [
    table('Attributes', ['attribute', 'property', 'type', 'default', 'description'],
      (declaration.attributes ?? []).map((a) => ({
        key: a.name,
        cells: [a.name, a.fieldName ?? null, a.type?.text ?? null, a.default ?? null, describe(a)],
      })), `${tag}-attributes`),
    table('Properties', ['property', 'attribute', 'type', 'description'],
      fields.map((f) => ({
        key: f.name,
        cells: [f.name, f.attribute ?? null, f.type ? `${f.readonly ? 'readonly ' : ''}${f.type.text}` : null, describe(f)],
      })), `${tag}-properties`),
    table('Methods', ['method', 'description'],
      methods.map((m) => ({ key: m.name, cells: [signature(m), describe(m)] })), `${tag}-methods`),
    table('Events', ['event', 'type', 'description'],
      (declaration.events ?? []).map((e) => ({ key: e.name, cells: [e.name, e.type?.text ?? null, describe(e)] })), `${tag}-events`),
    table('Slots', ['slot', 'description'],
      (declaration.slots ?? []).map((s) => ({ key: s.name, cells: [s.name === '' ? '(default)' : s.name, describe(s)] })), `${tag}-slots`),
    table('CSS parts', ['part', 'description'],
      (declaration.cssParts ?? []).map((p) => ({ key: p.name, cells: [`::part(${p.name})`, describe(p)] })), `${tag}-parts`),
    table('CSS custom properties', ['property', 'default', 'description'],
      (declaration.cssProperties ?? []).map((p) => ({ key: p.name, cells: [p.name, p.default ?? null, describe(p)] })), `${tag}-css-properties`),
  ];
  for (const part of parts) if (part) section.append(part);
  return section;
}

function render(): void {
  const host = byId('reference');
  host.replaceChildren();
  const elements: { declaration: Declaration; module: Module }[] = [];
  for (const module of manifest.modules) {
    for (const declaration of module.declarations ?? []) {
      if (declaration.customElement && declaration.tagName) elements.push({ declaration, module });
    }
  }
  // The main element first.
  elements.sort((a, b) => Number(b.declaration.tagName === 'planar-mirror') - Number(a.declaration.tagName === 'planar-mirror'));

  const toc = element('ul', undefined, 'toc');
  for (const { declaration } of elements) {
    const link = element('a');
    link.href = `#${declaration.tagName}`;
    link.append(code(`<${declaration.tagName}>`));
    const item = element('li');
    item.append(link);
    toc.append(item);
  }
  const exportsItem = element('li');
  const exportsLink = element('a', 'Everything exported');
  exportsLink.href = '#exports';
  exportsItem.append(exportsLink);
  toc.append(exportsItem);
  host.append(toc);

  for (const { declaration, module } of elements) host.append(renderElement(declaration, module));

  const index = manifest.modules.find((m) => m.path === 'dist/index.js');
  if (index?.exports?.length) {
    const section = element('section');
    section.id = 'exports';
    const list = element('p');
    index.exports.forEach((entry, i) => {
      if (i > 0) list.append(document.createTextNode(', '));
      // `export * from './x.js'`: name the module re-exported.
      list.append(code(entry.name === '*' ? `* from ${entry.declaration.module ?? '?'}` : entry.name));
    });
    const intro = element('p');
    intro.append(document.createTextNode('Besides the elements, '), code("'planar-mirror'"), document.createTextNode(' exports the scene objects, the renderer, the math and the types:'));
    section.append(element('h2', 'Everything exported'), intro, list);
    host.append(section);
  }
}

render();
