import type { PropertyDeclarations } from 'lit';
import { describeValue } from '../text/value-text.js';
import type { AttributeSpec } from './attribute-spec.js';
import { specValueText } from './property-values.js';
import { messageOf } from '../errors.js';
import { reportError } from './report-error.js';

/** How one attribute's value is read (its property's getter) and applied (its text, or null: absent). */
export interface AttributeBinding {
  read(): unknown;
  /** @throws PlanarMirrorError on a bad value, before changing anything */
  apply(text: string | null): void;
}

/** Values of a boolean attribute that HTML reads as present (on), but an author meant as off. */
const OFF_WORDS = new Set(['off', 'false', 'no', '0', 'none']);

/**
 * lit's declarations of the attributes of `specs`: lit observes them (no hand-written
 * observedAttributes) and keeps a property set before the element upgraded (React's props, a
 * framework's first render) for the first update. `noAccessor`: the accessors are
 * {@link defineAttributeAccessors}', and an attribute's change reaches its binding as text.
 */
export function attributeProperties(specs: readonly AttributeSpec[]): PropertyDeclarations {
  return Object.fromEntries(specs.map((spec) => [spec.property, { attribute: spec.name, noAccessor: true }]));
}

/** An element whose attributes an {@link ElementAttributes} applies (a private field of the element, by this name). */
interface AttributeOwner {
  readonly elementAttributes: ElementAttributes;
}

/**
 * Makes each row's property on `prototype`: reading asks the element's binding, setting
 * converts the value to attribute text ({@link specValueText}) and applies it as the attribute
 * would be. The TypeScript types of the properties are an interface merged with the class.
 */
export function defineAttributeAccessors(prototype: object, specs: readonly AttributeSpec[]): void {
  for (const spec of specs) {
    Object.defineProperty(prototype, spec.property, {
      get(this: AttributeOwner) {
        return this.elementAttributes.read(spec.name);
      },
      set(this: AttributeOwner, value: unknown) {
        this.elementAttributes.setProperty(spec, value);
      },
      configurable: true,
      enumerable: true,
    });
  }
}

/**
 * Applies an element's attributes and properties through their bindings, shared by
 * `<planar-mirror>` and `<mirror-surface>` (their mirror attributes are one set of rows and
 * bindings). A bad value never throws into the page: it warns, fires `error` and keeps the
 * last good value. A boolean attribute is HTML's: present (any value) is on; a value that
 * reads as "off" warns that it is on.
 */
export class ElementAttributes {
  private readonly byName: ReadonlyMap<string, AttributeSpec>;

  /** `applied` is called after a value was applied (the element asks for a frame). */
  constructor(
    private readonly host: HTMLElement,
    specs: readonly AttributeSpec[],
    private readonly bindings: ReadonlyMap<string, AttributeBinding>,
    private readonly applied: (name: string) => void,
  ) {
    this.byName = new Map(specs.map((spec) => [spec.name, spec]));
  }

  read(name: string): unknown {
    return this.bindings.get(name)!.read();
  }

  /** An attribute changed (attributeChangedCallback); false when it is not one of the table's. */
  changed(name: string, value: string | null): boolean {
    const spec = this.byName.get(name);
    if (!spec) return false;
    // Applied even when the text is unchanged: a property set since may have replaced the value.
    if (spec.kind === 'boolean' && value !== null && OFF_WORDS.has(value.trim().toLowerCase())) {
      reportError(this.host, {
        type: 'attribute',
        attribute: name,
        value,
        message: `${name} is a boolean attribute: present means on, whatever its value; remove it to turn it off`,
      });
    }
    this.apply(spec, spec.kind === 'boolean' && value !== null ? '' : value, value ?? '');
    return true;
  }

  /** Sets `spec`'s property: converts the value, then applies it as attribute text. */
  setProperty(spec: AttributeSpec, value: unknown): void {
    let text: string | null;
    try {
      text = specValueText(spec, value);
    } catch (error) {
      reportError(this.host, { type: 'attribute', message: messageOf(error), attribute: spec.name, value: describeValue(value) });
      return;
    }
    this.apply(spec, text, text ?? '');
  }

  private apply(spec: AttributeSpec, text: string | null, shown: string): void {
    try {
      this.bindings.get(spec.name)!.apply(text);
    } catch (error) {
      reportError(this.host, { type: 'attribute', message: messageOf(error), attribute: spec.name, value: shown });
      return;
    }
    this.applied(spec.name);
  }
}
