import { FREE_EXPLANATION, STAGES, type Stage } from './stages';

const FREE = 'free';

/** The stage `<select>` and its one-sentence explanation. */
export class StageSelector {
  private current: Stage | null = null;

  constructor(
    private readonly select: HTMLSelectElement,
    private readonly explanation: HTMLElement,
    onPick: (stage: Stage) => void,
  ) {
    select.add(new Option('Free: your own settings', FREE));
    STAGES.forEach((stage, i) => select.add(new Option(stage.title, String(i))));
    select.addEventListener('change', () => {
      const stage = STAGES[Number(select.value)];
      this.show(stage ?? null);
      if (stage) onPick(stage);
    });
    this.show(null);
  }

  /** Called after a control changed `attribute`: leaving a stage's own settings leaves the stage. */
  noteChange(attribute: string): void {
    if (this.current && attribute !== 'camera-orbit' && attribute in this.current.attributes) this.show(null);
  }

  /** Back to free settings (Reset, demos). */
  clear(): void {
    this.show(null);
  }

  private show(stage: Stage | null): void {
    this.current = stage;
    this.select.value = stage ? String(STAGES.indexOf(stage)) : FREE;
    this.explanation.textContent = stage ? stage.explanation : FREE_EXPLANATION;
  }
}
