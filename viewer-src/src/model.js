// The numbers of the viewer, in float64, with no drawing: the networks, the linear regressions, the PCA
// posture and the range checks. Each function mirrors one Python function of tonguepipe (named in its
// comment) so that the page's prediction equals Python's to round-off.

/** base64 -> ArrayBuffer (little-endian data, as numpy's '<f8'/'<u4' tobytes). */
export function decodeBase64(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

export const f64 = (b64) => new Float64Array(decodeBase64(b64));
export const u32 = (b64) => new Uint32Array(decodeBase64(b64));

/** Min/max scaling to [-1, 1] as tonguepipe.analysis.nets._scale (a constant column has span 1). */
function span(lo, hi) {
  return hi > lo ? hi - lo : 1.0;
}

/**
 * A feed-forward network as tonguepipe.analysis.nets.Net.predict: inputs scaled to [-1, 1], tanh hidden
 * layers, a linear output layer, outputs scaled back. spec.layers[i] = {n_in, n_out, W (n_in*n_out,
 * row-major: W[i*n_out + j] from input i to neuron j), b (n_out)}.
 */
export class Network {
  constructor(spec) {
    this.layers = spec.layers.map((l) => ({ nIn: l.n_in, nOut: l.n_out, W: Float64Array.from(l.W), b: Float64Array.from(l.b) }));
    this.inMin = Float64Array.from(spec.in_min);
    this.inMax = Float64Array.from(spec.in_max);
    this.outMin = Float64Array.from(spec.out_min);
    this.outMax = Float64Array.from(spec.out_max);
    this.nIn = this.inMin.length;
    this.nOut = this.outMin.length;
  }

  predict(x) {
    let h = new Float64Array(this.nIn);
    for (let i = 0; i < this.nIn; i++) h[i] = (2.0 * (x[i] - this.inMin[i])) / span(this.inMin[i], this.inMax[i]) - 1.0;
    const last = this.layers.length - 1;
    this.layers.forEach((L, li) => {
      const z = new Float64Array(L.nOut);
      for (let j = 0; j < L.nOut; j++) {
        let s = 0.0;
        for (let i = 0; i < L.nIn; i++) s += h[i] * L.W[i * L.nOut + j];
        s += L.b[j];
        z[j] = li < last ? Math.tanh(s) : s;
      }
      h = z;
    });
    const y = new Float64Array(this.nOut);
    for (let j = 0; j < this.nOut; j++) y[j] = (h[j] + 1.0) * 0.5 * span(this.outMin[j], this.outMax[j]) + this.outMin[j];
    return y;
  }
}

/** tonguepipe.analysis.regression.LinearModel.predict: intercept + x @ coef (coef p x q, row-major). */
export class Linear {
  constructor(spec) {
    this.p = spec.p;
    this.q = spec.q;
    this.coef = Float64Array.from(spec.coef);
    this.intercept = Float64Array.from(spec.intercept);
  }

  predict(x) {
    const y = new Float64Array(this.q);
    for (let j = 0; j < this.q; j++) {
      let s = 0.0;
      for (let i = 0; i < this.p; i++) s += x[i] * this.coef[i * this.q + j];
      y[j] = this.intercept[j] + s;
    }
    return y;
  }
}

/**
 * ViewerModel.posture: mean + sum_j params[j] * components[j] into out (3n), components k x 3n row-major.
 */
export function posture(mean, components, params, out) {
  const m = mean.length;
  out.set(mean);
  for (let j = 0; j < params.length; j++) {
    const p = params[j];
    const off = j * m;
    for (let i = 0; i < m; i++) out[i] += p * components[off + i];
  }
  return out;
}

/** |x - rest| per node (mm) into mag (n). */
export function displacementMagnitude(x, rest, mag) {
  const n = mag.length;
  let max = 0;
  for (let i = 0; i < n; i++) {
    const dx = x[3 * i] - rest[3 * i];
    const dy = x[3 * i + 1] - rest[3 * i + 1];
    const dz = x[3 * i + 2] - rest[3 * i + 2];
    mag[i] = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (mag[i] > max) max = mag[i];
  }
  return max;
}

/** The App. C hull test (viewer_files.inside_hull): every rows . x <= tol. Returns {inside, worst}. */
export function hullCheck(rows, k, x, tol) {
  const m = rows.length / k;
  let worst = -Infinity;
  for (let f = 0; f < m; f++) {
    let s = 0.0;
    for (let j = 0; j < k; j++) s += rows[f * k + j] * x[j];
    if (s > worst) worst = s;
  }
  return { inside: worst <= tol, worst };
}

/** The min/max box of the sample (analysis.hull.in_box, tol in mm): the parameters outside it, by index. */
export function outsideBox(lo, hi, x, tol) {
  const out = [];
  for (let j = 0; j < x.length; j++) if (x[j] < lo[j] - tol || x[j] > hi[j] + tol) out.push(j);
  return out;
}
