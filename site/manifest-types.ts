// The parts of the custom-elements.json schema (1.0) that the reference page reads.

export interface TypeText {
  text: string;
}

export interface Documented {
  name: string;
  description?: string;
  summary?: string;
  deprecated?: boolean | string;
}

export interface Attribute extends Documented {
  type?: TypeText;
  default?: string;
  fieldName?: string;
}

export interface Parameter extends Documented {
  type?: TypeText;
  default?: string;
  optional?: boolean;
}

export interface Member extends Documented {
  kind: 'field' | 'method';
  type?: TypeText;
  default?: string;
  static?: boolean;
  readonly?: boolean;
  privacy?: 'public' | 'private' | 'protected';
  attribute?: string;
  parameters?: Parameter[];
  return?: { type?: TypeText; description?: string };
}

export interface Event extends Documented {
  type?: TypeText;
}

export interface Declaration extends Documented {
  kind: string;
  customElement?: boolean;
  tagName?: string;
  attributes?: Attribute[];
  members?: Member[];
  events?: Event[];
  slots?: Documented[];
  cssParts?: Documented[];
  cssProperties?: (Documented & { default?: string; syntax?: string })[];
}

export interface Export {
  kind: 'js' | 'custom-element-definition';
  name: string;
  declaration: { name: string; module?: string };
}

export interface Module {
  kind: string;
  path: string;
  declarations?: Declaration[];
  exports?: Export[];
}

export interface Manifest {
  schemaVersion: string;
  modules: Module[];
}
