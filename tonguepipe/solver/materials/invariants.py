"""FEBio's deviatoric response of an uncoupled law W̃(Ĩ1, Ĩ2) from its derivatives W1 = ∂W̃/∂Ĩ1,
W2 = ∂W̃/∂Ĩ2 and W11 = ∂²W̃/∂Ĩ1² (W12 = W22 = 0), as FEMooneyRivlin/FEVerondaWestmann/FEArrudaBoyce write it:

σ̃ = (2/J) dev[(W1 + W2 Ĩ1) B̃ − W2 B̃²];
𝕔̃ = −⅔(σ̃⊗I + I⊗σ̃) + (4/(3J)) W_C (𝕀 − I⊗I/3) + 𝕔_w, W_C = W1 Ĩ1 + 2 W2 Ĩ2,
𝕔_w = (4/J)[(W11 + W2) B̃⊗B̃ − W2 B̃⊙B̃] − (4/(3J))(M⊗I + I⊗M) + (4/(9J)) (W11 Ĩ1² + 2 W2 Ĩ2) I⊗I,
M = Ĩ1 (W11 + W2) B̃ − W2 B̃².
"""

from __future__ import annotations

import numpy as np

from .tensors import I3, I4, IxI, dev, dyad, dyad1s, odot, scal, scal4, trace


def dev_cauchy_green(F: np.ndarray, J: np.ndarray):
    """B̃, B̃², Ĩ1, Ĩ2."""
    B = F @ np.swapaxes(F, -1, -2) * scal(J ** (-2.0 / 3.0))
    B2 = B @ B
    I1 = trace(B)
    return B, B2, I1, 0.5 * (I1 * I1 - trace(B2))


def response(B, B2, I1, I2, J, W1, W2, W11, want_c: bool):
    """(σ̃, 𝕔̃) from the invariant derivatives (arrays (N,) or scalars)."""
    W1, W2, W11 = (np.broadcast_to(np.asarray(w, dtype=float), J.shape) for w in (W1, W2, W11))
    T = scal(W1 + W2 * I1) * B - scal(W2) * B2
    s = scal(2.0 / J) * dev(T)
    if not want_c:
        return s, None
    Ji = 1.0 / J
    Ib = np.broadcast_to(I3, B.shape)
    WC = W1 * I1 + 2.0 * W2 * I2
    CWWC = W11 * I1 * I1 + 2.0 * I2 * W2
    M = scal(I1 * (W11 + W2)) * B - scal(W2) * B2
    cw = (scal4((W11 + W2) * 4.0 * Ji) * dyad(B, B) - scal4(W2 * 4.0 * Ji) * odot(B, B)
          - scal4(4.0 / 3.0 * Ji) * dyad1s(M, Ib) + scal4(4.0 / 9.0 * Ji * CWWC) * IxI)
    c = -2.0 / 3.0 * dyad1s(s, Ib) + scal4(4.0 / 3.0 * Ji * WC) * (I4 - IxI / 3.0) + cw
    return s, c
