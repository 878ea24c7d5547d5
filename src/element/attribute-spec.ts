// The shape of one row of the attribute table (attribute-table.ts) and of its prose
// (attribute-docs.ts). A row is plain data: the element's lit properties, the converters of its
// property setters, custom-elements.json, the README's attribute table, the framework types and
// the playground's controls are all made from it, so a name, a type or a default is written once.

/**
 * How an attribute's text is read and what its property takes:
 * - `list`: `count` numbers (the property takes an array-like of numbers or the text);
 * - `number`: one number (or its text);
 * - `boolean`: an HTML boolean attribute, present or absent (the property takes true / false);
 * - `choice`: one of `choices` (a string);
 * - `text`: free text, a URL or a CSS colour (a string);
 * - `points`: polygon corners (pairs, a flat list of numbers, or the text).
 */
export type AttributeKind = 'list' | 'number' | 'boolean' | 'choice' | 'text' | 'points';

/** Where an attribute is shown in the docs and the playground. */
export type AttributeGroup = 'mirror' | 'rendering' | 'light' | 'animation' | 'camera' | 'loading' | 'content';

/** One attribute of `<planar-mirror>` or `<mirror-surface>`. */
export interface AttributeSpec {
  /** The attribute, kebab-case. */
  readonly name: string;
  /** Its property, camelCase. */
  readonly property: string;
  readonly kind: AttributeKind;
  /** For `list`: how many numbers. */
  readonly count?: number;
  /** For `choice`: the words allowed. */
  readonly choices?: readonly string[];
  /** The default as attribute text (what an absent attribute means); null: unset, the doc says what that means. */
  readonly default: string | null;
  readonly group: AttributeGroup;
}

/** An attribute's prose (attribute-docs.ts), beside its row. */
export interface AttributeDoc {
  /** The property's type as TypeScript text (what reading it gives), for the manifest and framework types. */
  readonly type: string;
  /** One short line (playground hints, manifest summary). */
  readonly summary: string;
  /** The whole meaning, Markdown with `code` (README, manifest description). */
  readonly doc: string;
}

/** kebab-case to camelCase: 'shadow-map-size' → 'shadowMapSize'. */
export function propertyName(attribute: string): string {
  return attribute.replace(/-([a-z])/g, (_, letter: string) => letter.toUpperCase());
}

/** The row named `name` in `table`; throws for a name that is not there (a typo in our own code). */
export function specOf(table: readonly AttributeSpec[], name: string): AttributeSpec {
  for (const spec of table) if (spec.name === name) return spec;
  throw new Error(`planar-mirror: no attribute ${JSON.stringify(name)} in the table`);
}
