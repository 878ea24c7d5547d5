/**
 * The `points` of an arched window mirror, `width` wide and `height` high, in the mirror's
 * frame (centred): the straight sides, then a semicircle of `segments` steps across the top.
 * Rounded to millimetres, so the text stays short enough to read in markup.
 */
export function archPoints(width: number, height: number, segments = 24): string {
  const radius = width / 2;
  const springing = height / 2 - radius;
  const round = (value: number) => Math.round(value * 1000) / 1000 + 0;
  const corners: string[] = [`${-radius} ${-height / 2}`, `${radius} ${-height / 2}`];
  for (let i = 0; i <= segments; i++) {
    const angle = (Math.PI * i) / segments;
    corners.push(`${round(radius * Math.cos(angle))} ${round(springing + radius * Math.sin(angle))}`);
  }
  return corners.join(', ');
}
