// Pixels the tests count in pictures: exact colours near a point (the lines drawn over the picture), and
// the brightest point of a reference image (a highlight).

/**
 * Pixels of each colour (exactly, in 8 bits): in the whole picture, and within `radius` of `center` (a
 * square, in pixels).
 * @param {{data: ArrayLike<number>, width: number, height: number}} png RGBA, row by row from the top
 * @param {Record<string, readonly number[]>} colors RGB in [0, 1], by name
 * @param {number[]} [center] [x, y]
 * @param {number} [radius]
 * @returns {{all: Record<string, number>, near: Record<string, number>}}
 */
export function colorCounts(png, colors, center = [0, 0], radius = 0) {
  const targets = Object.entries(colors).map(([k, c]) => [k, c.map((x) => Math.round(x * 255))]);
  const zero = () => Object.fromEntries(Object.keys(colors).map((k) => [k, 0]));
  const all = zero();
  const near = zero();
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      const i = 4 * (y * png.width + x);
      for (const [k, [r, g, b]] of targets) {
        if (png.data[i] !== r || png.data[i + 1] !== g || png.data[i + 2] !== b) continue;
        all[k]++;
        if (Math.max(Math.abs(x - center[0]), Math.abs(y - center[1])) <= radius) near[k]++;
      }
    }
  }
  return { all, near };
}

/**
 * The centroid of the brightest covered pixels (R + G + B) of a reference renderer's image.
 * @param {{width: number, height: number, rgba: ArrayLike<number>, coverage: ArrayLike<number>}} image
 * @returns {{x: number, y: number}} pixels from the top left (a pixel's centre at +0.5)
 */
export function brightest(image) {
  let best = -1, sx = 0, sy = 0, count = 0;
  for (let i = 0; i < image.width * image.height; i++) {
    if (!image.coverage[i]) continue;
    const value = image.rgba[4 * i] + image.rgba[4 * i + 1] + image.rgba[4 * i + 2];
    if (value > best) { best = value; sx = 0; sy = 0; count = 0; }
    if (value === best) { sx += (i % image.width) + 0.5; sy += Math.floor(i / image.width) + 0.5; count++; }
  }
  return { x: sx / count, y: sy / count };
}
