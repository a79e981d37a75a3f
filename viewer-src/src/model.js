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

/** The palate's faces as centres, unit normals (towards the tongue) and areas, for palateFootprint. */
export function palateFaces(points, faces) {
  const f = faces.length / 3;
  const centre = new Float64Array(3 * f);
  const normal = new Float64Array(3 * f);
  const area = new Float64Array(f);
  for (let k = 0; k < f; k++) {
    const a = 3 * faces[3 * k], b = 3 * faces[3 * k + 1], c = 3 * faces[3 * k + 2];
    const e1 = [points[b] - points[a], points[b + 1] - points[a + 1], points[b + 2] - points[a + 2]];
    const e2 = [points[c] - points[a], points[c + 1] - points[a + 1], points[c + 2] - points[a + 2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const len = Math.hypot(n[0], n[1], n[2]) || 1;
    area[k] = len / 2;
    for (let i = 0; i < 3; i++) {
      centre[3 * k + i] = (points[a + i] + points[b + i] + points[c + i]) / 3;
      normal[3 * k + i] = n[i] / len;
    }
  }
  return { centre, normal, area, n: f };
}

/** The posture's footprint on the palate (ViewerModel.footprint in Python): out[k] = 1 where a node of x
 * (3n mm) lies within `reach` of face k's centre across its normal and at most `touch` in front of it. */
export function palateFootprint(pf, x, reach, touch, out) {
  const n = x.length / 3;
  const r2 = reach * reach;
  let area = 0;
  for (let k = 0; k < pf.n; k++) {
    const cx = pf.centre[3 * k], cy = pf.centre[3 * k + 1], cz = pf.centre[3 * k + 2];
    const nx = pf.normal[3 * k], ny = pf.normal[3 * k + 1], nz = pf.normal[3 * k + 2];
    let hit = 0;
    for (let i = 0; i < n && !hit; i++) {
      const dx = x[3 * i] - cx, dy = x[3 * i + 1] - cy, dz = x[3 * i + 2] - cz;
      const along = dx * nx + dy * ny + dz * nz;
      if (along <= touch && dx * dx + dy * dy + dz * dz - along * along <= r2) hit = 1;
    }
    out[k] = hit;
    if (hit) area += pf.area[k];
  }
  return area;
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

/** x with M x = b (M m x m row-major, copied), Gaussian elimination with partial pivoting; null if singular. */
function solveSmall(M, b, m) {
  const A = Float64Array.from(M);
  const x = Float64Array.from(b);
  for (let c = 0; c < m; c++) {
    let r = c;
    for (let i = c + 1; i < m; i++) if (Math.abs(A[i * m + c]) > Math.abs(A[r * m + c])) r = i;
    if (A[r * m + c] === 0) return null;
    if (r !== c) {
      for (let j = 0; j < m; j++) { const t = A[c * m + j]; A[c * m + j] = A[r * m + j]; A[r * m + j] = t; }
      const t = x[c]; x[c] = x[r]; x[r] = t;
    }
    for (let i = c + 1; i < m; i++) {
      const f = A[i * m + c] / A[c * m + c];
      for (let j = c; j < m; j++) A[i * m + j] -= f * A[c * m + j];
      x[i] -= f * x[c];
    }
  }
  for (let c = m - 1; c >= 0; c--) {
    let s = x[c];
    for (let j = c + 1; j < m; j++) s -= A[c * m + j] * x[j];
    x[c] = s / A[c * m + c];
  }
  return x;
}

// tonguepipe.analysis.hull.GAUGE_TOL and SLACK_TOL (their comments say why)
const GAUGE_TOL = 1e-9;
const SLACK_TOL = 1e-11;
const GAUGE_MAX_PIVOTS = 5000;

/**
 * The hull's gauge about the origin, as tonguepipe.analysis.hull.gauge (and gauge_lp): the least t with x/t
 * in the hull of the sample, max a.x over {a : p_i.a <= 1 for every sample point p_i}, by the same small
 * simplex (hull._gauge_one: k crash steps from a = 0 to a vertex, then pivots with Bland's rule).
 * Built once per sample (n x k row-major, scaled here by its spread as Python does); gauge(x) per query.
 */
export class HullGauge {
  constructor(sample, k) {
    const n = sample.length / k;
    this.n = n;
    this.k = k;
    this.scale = new Float64Array(k);
    for (let j = 0; j < k; j++) {
      let m = 0;
      for (let i = 0; i < n; i++) m += sample[i * k + j];
      m /= n;
      let v = 0;
      for (let i = 0; i < n; i++) v += (sample[i * k + j] - m) ** 2;
      const sd = Math.sqrt(v / n);
      this.scale[j] = sd > 0 ? sd : 1.0;
    }
    this.G = new Float64Array(n * k);
    let gmax = 0;
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < k; j++) {
        const g = sample[i * k + j] / this.scale[j];
        this.G[i * k + j] = g;
        gmax = Math.max(gmax, Math.abs(g));
      }
    }
    this.gmax = gmax || 1.0;
    this.gd = new Float64Array(n);
    this.iterations = 0;
  }

  /** The first row to block a move from a along d (ties: smallest index), {i, t}; active rows excluded. */
  block(a, d, W) {
    const { n, k, G, gd } = this;
    let dd = 0;
    for (let j = 0; j < k; j++) dd += d[j] * d[j];
    const rise = GAUGE_TOL * this.gmax * Math.sqrt(dd);
    let best = -1;
    let tBest = Infinity;
    for (let i = 0; i < n; i++) {
      let sd = 0;
      let sa = 0;
      for (let j = 0; j < k; j++) { sd += G[i * k + j] * d[j]; sa += G[i * k + j] * a[j]; }
      gd[i] = sd;
      if (!(sd > rise) || W.includes(i)) continue;
      let s = 1.0 - sa;
      if (s < SLACK_TOL) s = 0.0;
      const t = s / sd;
      if (t < tBest) { tBest = t; best = i; }
    }
    if (best < 0) throw new Error('hull gauge: unbounded (the origin is not inside the hull)');
    return { i: best, t: tBest };
  }

  rows(W) {
    const { k, G } = this;
    const B = new Float64Array(W.length * k);
    W.forEach((i, r) => { for (let j = 0; j < k; j++) B[r * k + j] = G[i * k + j]; });
    return B;
  }

  gauge(x) {
    const { k } = this;
    const c = new Float64Array(k);
    let cc = 0;
    for (let j = 0; j < k; j++) { c[j] = x[j] / this.scale[j]; cc += c[j] * c[j]; }
    this.iterations = 0;
    if (cc === 0) return 0.0;
    let a = new Float64Array(k);
    const W = [];
    for (let step = 0; step < k; step++) { // crash: one more active row each step
      let d = Float64Array.from(c);
      let axis = 0;
      for (;;) {
        const m = W.length;
        if (m) { // d minus its part in the span of the active rows: d - A^T (A A^T)^-1 A d
          const A = this.rows(W);
          const AAt = new Float64Array(m * m);
          const Ad = new Float64Array(m);
          for (let r = 0; r < m; r++) {
            for (let q = 0; q < m; q++) { let s = 0; for (let j = 0; j < k; j++) s += A[r * k + j] * A[q * k + j]; AAt[r * m + q] = s; }
            let s = 0;
            for (let j = 0; j < k; j++) s += A[r * k + j] * d[j];
            Ad[r] = s;
          }
          const mu = solveSmall(AAt, Ad, m);
          if (!mu) throw new Error('hull gauge: a singular basis (the sample is flat)');
          for (let r = 0; r < m; r++) for (let j = 0; j < k; j++) d[j] -= A[r * k + j] * mu[r];
        }
        let dd = 0;
        for (let j = 0; j < k; j++) dd += d[j] * d[j];
        if (dd > GAUGE_TOL * (axis === 0 ? cc : 1.0)) break;
        d = new Float64Array(k);
        d[axis] = 1.0;
        axis += 1;
      }
      const { i, t } = this.block(a, d, W);
      for (let j = 0; j < k; j++) a[j] += t * d[j];
      W.push(i);
      this.iterations += 1;
    }
    const ones = new Float64Array(k).fill(1.0);
    for (;;) { // simplex pivots
      const B = this.rows(W);
      const Bt = new Float64Array(k * k);
      for (let r = 0; r < k; r++) for (let q = 0; q < k; q++) Bt[r * k + q] = B[q * k + r];
      a = solveSmall(B, ones, k);
      const lam = solveSmall(Bt, c, k);
      if (!a || !lam) throw new Error('hull gauge: a singular basis (the sample is flat)');
      let sumAbs = 0;
      for (let r = 0; r < k; r++) sumAbs += Math.abs(lam[r]);
      let leave = -1;
      for (let r = 0; r < k; r++) if (lam[r] < -GAUGE_TOL * sumAbs && (leave < 0 || W[r] < W[leave])) leave = r;
      if (leave < 0) {
        let v = 0;
        for (let j = 0; j < k; j++) v += c[j] * a[j];
        return v;
      }
      const e = new Float64Array(k);
      e[leave] = -1.0;
      const d = solveSmall(B, e, k);
      W[leave] = this.block(a, d, W).i;
      this.iterations += 1;
      if (this.iterations > GAUGE_MAX_PIVOTS) throw new Error('hull gauge: the simplex did not converge');
    }
  }
}
