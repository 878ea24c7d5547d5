/**
 * The element's text alternative (`alt`): the canvas's accessible name. The attribute table
 * gives it its value and its default; the element renders it.
 */
export class ElementDescription {
  alt!: string;

  constructor(private readonly host: { requestUpdate(): void }) {}

  setAlt(text: string): void {
    this.alt = text;
    this.host.requestUpdate();
  }
}
