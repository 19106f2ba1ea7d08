/* SPDX-License-Identifier: GPL-3.0-or-later */
/* well_transfer.c - the square well's share of the Grad-Enskog
 * collisional transfer (docs/physics.md section 12.4): the core's pair
 * weight g(d+)/chi = exp(eps/T) and the integrals of the impulses at the
 * well's edge (entry, escape, bounce at separation lambda d) over the
 * Maxwellian of the normal relative speed, in closed form. */
#include <math.h>

#include <gsl/gsl_sf_bessel.h>

#include "internal.h"

int sqwi_well_transfer_eval(double beta, sqwi_well_transfer *out) {
  sqwi_well_transfer w = {0};
  if (!(beta >= 0) || !isfinite(beta)) return SQW_EINVAL;
  double E = exp(beta), Em1 = expm1(beta);
  if (!isfinite(E)) return SQW_ERANGE; /* eps/T > 709 */
  w.core = E;
  w.iso = -Em1;
  if (beta > 1e-200) { /* below, each edge term is O(beta^2 log beta): 0 */
    /* In x = w/sqrt(2T/m), the edge's step a = 4 eps/m is 2 beta.
     * S = Int_0^inf x sqrt(x^2 + 2 beta) exp(-x^2/2) dx / sqrt(2 pi)
     * (an incomplete gamma function) and Kt = Int_0^inf x^2
     * sqrt(x^2 + 2 beta) exp(-x^2/2) dx = beta e^(beta/2) K1(beta/2).
     * The bound pairs' flux exp(beta) Int_0^sqrt(2 beta) x^2 exp(-x^2/2)
     * dx / sqrt(2 pi) is exp(beta)/2 - S (the escapes map onto the
     * entries), which makes the flow term the anisotropy's with the
     * opposite sign (docs/physics.md section 12.4). */
    double S = (sqrt(2 * beta) + sqrt(M_PI / 2) * E * erfc(sqrt(beta))) / sqrt(2 * M_PI);
    gsl_sf_result k1; /* no error path for an argument > 0 */
    gsl_sf_bessel_K1_scaled_e(beta / 2, &k1);
    double Kt = beta * k1.val;
    w.aniso = beta * (S + 0.5) - Em1;
    w.shear = 2 * E - beta - Kt;
    w.flow = -w.aniso;
  }
  *out = w;
  return isfinite(w.aniso) && isfinite(w.shear) && isfinite(w.flow) ? SQW_OK : SQW_ERANGE;
}
