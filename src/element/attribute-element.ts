import type { PropertyDeclarations } from 'lit';
import { messageOf } from '../errors.js';
import { describeValue } from '../text/value-text.js';
import type { AnyAttributeSpec } from './attribute-spec.js';
import { reportError } from './report-error.js';

/** Values of a boolean attribute that HTML reads as present (on), but an author meant as off. */
const OFF_WORDS = new Set(['off', 'false', 'no', '0', 'none']);

/**
 * lit's declarations of the attributes of `specs`: lit observes them (no hand-written
 * observedAttributes) and keeps a property set before the element upgraded (React's props, a
 * framework's first render) for the first update. `noAccessor`: the accessors are
 * {@link defineAttributeAccessors}', and an attribute's change reaches its row as text.
 */
export function attributeProperties(specs: readonly AnyAttributeSpec<never>[]): PropertyDeclarations {
  return Object.fromEntries(specs.map((spec) => [spec.property, { attribute: spec.name, noAccessor: true }]));
}

/** An element whose attributes an {@link ElementAttributes} applies (a private field of the element, by this name). */
interface AttributeOwner {
  readonly elementAttributes: ElementAttributes<unknown>;
}

/**
 * Makes each row's property on `prototype`: reading is the row's `get`, setting gives the value
 * to {@link ElementAttributes.setProperty}. Their TypeScript types are the generated interfaces
 * (generated/*-properties.ts) merged with the classes.
 */
export function defineAttributeAccessors(prototype: object, specs: readonly AnyAttributeSpec<never>[]): void {
  for (const spec of specs) {
    Object.defineProperty(prototype, spec.property, {
      get(this: AttributeOwner) {
        return this.elementAttributes.read(spec.name);
      },
      set(this: AttributeOwner, value: unknown) {
        this.elementAttributes.setProperty(spec.name, value);
      },
      configurable: true,
      enumerable: true,
    });
  }
}

/**
 * The one path every attribute and property takes, for `<planar-mirror>` and `<mirror-surface>`
 * alike: text is parsed by the row's type, a script's value checked by it (typed values stay
 * typed), an absent attribute or a null / undefined property is the row's typed default, and
 * the row's `set` gives the value to its part. A bad value never throws into the page: it warns,
 * fires `error` and keeps the last good value. A boolean attribute is HTML's: present (any
 * value) is on; a value that reads as "off" warns that it is on.
 */
export class ElementAttributes<Target> {
  private readonly byName: ReadonlyMap<string, AnyAttributeSpec<Target>>;

  /** `applied` is called after a value was applied (the element asks for a frame). */
  constructor(
    private readonly host: HTMLElement,
    specs: readonly AnyAttributeSpec<Target>[],
    private readonly target: Target,
    private readonly applied: (name: string) => void,
  ) {
    this.byName = new Map(specs.map((spec) => [spec.name, spec]));
  }

  /** Gives every part its rows' defaults (once, as the element is made): no part keeps defaults of its own. */
  applyDefaults(): void {
    for (const spec of this.byName.values()) spec.set(this.target, spec.default);
  }

  read(name: string): unknown {
    return this.byName.get(name)!.get(this.target);
  }

  /** An attribute changed (attributeChangedCallback); false when it is not one of the table's. */
  changed(name: string, text: string | null): boolean {
    const spec = this.byName.get(name);
    if (!spec) return false;
    // Applied even when the text is unchanged: a property set since may have replaced the value.
    if (spec.type.kind === 'boolean' && text !== null && OFF_WORDS.has(text.trim().toLowerCase())) {
      reportError(this.host, {
        type: 'attribute',
        attribute: name,
        value: text,
        message: `${name} is a boolean attribute: present means on, whatever its value; remove it to turn it off`,
      });
    }
    this.apply(spec, text === null ? null : () => spec.type.parse(text, name), text ?? '');
    return true;
  }

  /** A property was set: its typed value (or the attribute's text) is checked by the row's type. */
  setProperty(name: string, value: unknown): void {
    const spec = this.byName.get(name)!;
    this.apply(spec, value === null || value === undefined ? null : () => spec.type.accept(value, name), typeof value === 'string' ? value : describeValue(value));
  }

  /** `value` null: the default; else the reader of the new value, which may throw. */
  private apply(spec: AnyAttributeSpec<Target>, value: (() => unknown) | null, shown: string): void {
    try {
      spec.set(this.target, value === null ? spec.default : value());
    } catch (error) {
      reportError(this.host, { type: 'attribute', message: messageOf(error), attribute: spec.name, value: shown });
      return;
    }
    this.applied(spec.name);
  }
}
