import type { ValueType } from './attribute-types.js';

// The shape of one row of the attribute tables (attribute-table.ts, mirror-attribute-table.ts)
// and of its prose (attribute-docs.ts). A row is the runtime: its value type parses the text
// and checks script values, its typed default is what an absent attribute means, and `set` /
// `get` are the one way the value reaches its part and is read back. The element's lit
// properties, custom-elements.json, the README's attribute table, the generated property
// types, the framework types and the playground's controls are all made from the same rows.

/** Where an attribute is shown in the docs and the playground. */
export type AttributeGroup = 'mirror' | 'rendering' | 'light' | 'animation' | 'camera' | 'loading' | 'content';

/** One attribute of `<planar-mirror>` or `<mirror-surface>`, applied to a `Target` (a mirror, the element's parts). */
export interface AttributeSpec<Target = never, T = unknown> {
  /** The attribute, kebab-case. */
  readonly name: string;
  /** Its property, camelCase. */
  readonly property: string;
  readonly group: AttributeGroup;
  readonly type: ValueType<T>;
  /**
   * What an absent attribute (or a property set to null or undefined) means, as a typed value;
   * null for "unset" (no up hint, no model, the model's framing: the part knows what that is).
   */
  readonly default: T | null;
  /**
   * For a row whose absence is decided by its part ({@link default} null: the camera's defaults
   * or a model's framing), what it means with nothing else deciding, for the docs; made from the
   * part's own constants, never written out here.
   */
  readonly shownDefault?: string;
  /** Gives the part its typed value (null: {@link default} was null). */
  set(target: Target, value: T | null): void;
  /** What reading the property gives (a copy: the page cannot change the part behind its back). */
  get(target: Target): unknown;
}

/** A row of any value type (the tables list rows of many). */
export type AnyAttributeSpec<Target> = AttributeSpec<Target, any>; 

/** An attribute's prose (attribute-docs.ts), beside its row. */
export interface AttributeDoc {
  /** The property's type as TypeScript text (what reading it gives), for the manifest and the generated types. */
  readonly type: string;
  /** One short line (playground hints, manifest summary). */
  readonly summary: string;
  /** The whole meaning, Markdown with `code` (README, manifest description). */
  readonly doc: string;
}

/** The default as attribute text (the docs' default column), or null when absent means unset; booleans have none. */
export function defaultText(spec: { readonly type: ValueType<unknown>; readonly default: unknown; readonly shownDefault?: string }): string | null {
  if (spec.type.kind === 'boolean') return null;
  if (spec.shownDefault !== undefined) return spec.shownDefault;
  return spec.default === null ? null : spec.type.format(spec.default);
}

/** kebab-case to camelCase: 'shadow-map-size' → 'shadowMapSize'. */
export function propertyName(attribute: string): string {
  return attribute.replace(/-([a-z])/g, (_, letter: string) => letter.toUpperCase());
}

/** The row named `name` in `table`; throws for a name that is not there (a typo in our own code). */
export function specOf<S extends { readonly name: string }>(table: readonly S[], name: string): S {
  for (const spec of table) if (spec.name === name) return spec;
  throw new Error(`planar-mirror: no attribute ${JSON.stringify(name)} in the table`);
}
