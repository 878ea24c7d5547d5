import {
  CONTROL_GROUPS,
  ORBIT_RANGES,
  type ControlSpec,
  type OrbitSpec,
  type RangeSpec,
  type SelectSpec,
  type SwitchSpec,
  type TextSpec,
} from './control-specs';

/** Applies one attribute change; returns the element's error message, or null when accepted. */
export type ApplyFn = (attribute: string, value: string | null) => string | null;

/** One widget: it writes its attribute on input, and `sync` reads the attribute back. */
interface Widget {
  attribute: string;
  row: HTMLElement;
  sync(): void;
}

/** Builds a widget for every attribute of `<planar-mirror>` into `container`. */
export class AttributeControls {
  private readonly widgets: Widget[] = [];

  constructor(
    container: HTMLElement,
    private readonly element: Element,
    private readonly apply: ApplyFn,
  ) {
    for (const group of CONTROL_GROUPS) {
      const fieldset = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = group.title;
      fieldset.append(legend);
      for (const spec of group.specs) {
        const widget = this.build(spec);
        this.widgets.push(widget);
        fieldset.append(widget.row);
      }
      container.append(fieldset);
    }
    this.sync();
  }

  /** Makes the widgets show the element's current attributes (and clears invalid marks); all without a name. */
  sync(attribute?: string): void {
    for (const widget of this.widgets) if (attribute === undefined || widget.attribute === attribute) widget.sync();
  }

  private build(spec: ControlSpec): Widget {
    switch (spec.kind) {
      case 'range':
        return this.buildRange(spec);
      case 'select':
        return this.buildSelect(spec);
      case 'switch':
        return this.buildSwitch(spec);
      case 'text':
        return this.buildText(spec);
      case 'orbit':
        return this.buildOrbit(spec);
    }
  }

  private read(attribute: string): string | null {
    return this.element.getAttribute(attribute);
  }

  private buildRange(spec: RangeSpec): Widget {
    const { row, body } = makeRow(spec, `ctl-${spec.attribute}`);
    const input = makeRange(`ctl-${spec.attribute}`, spec.min, spec.max, spec.step);
    const output = document.createElement('output');
    output.htmlFor.add(input.id);
    input.addEventListener('input', () => {
      output.value = input.value;
      this.apply(spec.attribute, input.value);
    });
    body.append(input, output);
    return {
      attribute: spec.attribute,
      row,
      sync: () => {
        const value = Number.parseFloat(this.read(spec.attribute) ?? '');
        input.value = String(Number.isFinite(value) ? value : spec.fallback);
        output.value = input.value;
      },
    };
  }

  private buildSelect(spec: SelectSpec): Widget {
    const { row, body } = makeRow(spec, `ctl-${spec.attribute}`);
    const select = document.createElement('select');
    select.id = `ctl-${spec.attribute}`;
    for (const option of spec.options) select.add(new Option(option, option));
    select.addEventListener('change', () => this.apply(spec.attribute, select.value));
    body.append(select);
    return {
      attribute: spec.attribute,
      row,
      sync: () => {
        const given = (this.read(spec.attribute) ?? spec.fallback).trim();
        const value = given.toLowerCase();
        if (spec.options.includes(value)) {
          select.value = value;
          return;
        }
        // A value set from elsewhere (a dropped file's blob: URL, the element's own markup):
        // shown as an extra choice rather than misreported as the default.
        if (given === '') {
          select.value = spec.fallback;
          return;
        }
        let extra = Array.from(select.options).find((option) => option.dataset.extra === 'true');
        if (!extra) {
          extra = new Option('', '');
          extra.dataset.extra = 'true';
          select.add(extra);
        }
        extra.value = given;
        extra.text = given.startsWith('blob:') ? 'your file' : given;
        select.value = given;
      },
    };
  }

  private buildSwitch(spec: SwitchSpec): Widget {
    const { row, body } = makeRow(spec, `ctl-${spec.attribute}`);
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = `ctl-${spec.attribute}`;
    box.addEventListener('change', () => this.apply(spec.attribute, box.checked ? '' : null));
    body.append(box);
    return {
      attribute: spec.attribute,
      row,
      sync: () => {
        // An HTML boolean attribute: present is on, whatever its value.
        box.checked = this.read(spec.attribute) !== null;
      },
    };
  }

  private buildText(spec: TextSpec): Widget {
    const { row, body } = makeRow(spec, `ctl-${spec.attribute}`);
    const input = document.createElement('input');
    input.type = 'text';
    input.id = `ctl-${spec.attribute}`;
    input.placeholder = spec.placeholder;
    input.spellcheck = false;
    input.autocomplete = 'off';
    // Applied on Enter or leaving the field, not per keystroke (half-typed values are errors).
    input.addEventListener('change', () => {
      const text = input.value.trim();
      const error = this.apply(spec.attribute, text === '' ? null : input.value);
      if (error === null) input.removeAttribute('aria-invalid');
      else input.setAttribute('aria-invalid', 'true');
      input.title = error ?? '';
    });
    body.append(input);
    return {
      attribute: spec.attribute,
      row,
      sync: () => {
        input.value = this.read(spec.attribute) ?? spec.fallback;
        input.removeAttribute('aria-invalid');
        input.title = '';
      },
    };
  }

  private buildOrbit(spec: OrbitSpec): Widget {
    const { row, body } = makeRow(spec, `ctl-${spec.attribute}-0`);
    body.classList.add('orbit');
    const inputs: HTMLInputElement[] = [];
    const outputs: HTMLOutputElement[] = [];
    ORBIT_RANGES.forEach((range, i) => {
      const label = document.createElement('span');
      label.className = 'sub-label';
      label.textContent = range.label;
      const input = makeRange(`ctl-${spec.attribute}-${i}`, range.min, range.max, range.step);
      input.setAttribute('aria-label', `camera-orbit ${range.label}`);
      const output = document.createElement('output');
      input.addEventListener('input', () => {
        output.value = input.value;
        this.apply(spec.attribute, inputs.map((x) => x.value).join(' '));
      });
      inputs.push(input);
      outputs.push(output);
      body.append(label, input, output);
    });
    return {
      attribute: spec.attribute,
      row,
      sync: () => {
        const parts = (this.read(spec.attribute) ?? '').trim().split(/[\s,]+/).map(Number);
        for (let i = 0; i < 3; i++) {
          const value = parts.length === 3 && Number.isFinite(parts[i]) ? parts[i] : spec.fallback[i];
          inputs[i].value = String(i === 0 ? ((value % 360) + 360) % 360 : value);
          outputs[i].value = inputs[i].value;
        }
      },
    };
  }
}

function makeRow(spec: ControlSpec, inputId: string): { row: HTMLElement; body: HTMLElement } {
  const row = document.createElement('div');
  row.className = `control control-${spec.kind}`;
  const label = document.createElement('label');
  label.htmlFor = inputId;
  label.className = 'control-name';
  label.textContent = spec.label;
  const hint = document.createElement('small');
  hint.className = 'control-hint';
  hint.textContent = spec.hint;
  const body = document.createElement('div');
  body.className = 'control-body';
  row.append(label, body, hint);
  return { row, body };
}

function makeRange(id: string, min: number, max: number, step: number): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = String(min);
  input.max = String(max);
  input.step = String(step);
  return input;
}
