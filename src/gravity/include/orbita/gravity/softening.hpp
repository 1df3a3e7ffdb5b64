#pragma once
// Softening policies: how the potential of a unit mass with softening length h behaves at r.
//
// A policy S provides
//   double support;                    // kernel radius in units of h; r >= support*h is Newtonian
//   double phi0(double h) const;       // phi(0, h), the self potential (0 = none, as for 1/r)
//   double dwdr(double r, double h) const;  // density kernel dW/dr (grad-h term)
//   void inner(double r, double h, Want w, double& phi, double& dphidr, double& dwdr) const;
//                                      // r < support*h: potential phi(r,h) (-> -1/r outside;
//                                      // if w.phi), its radial derivative, and (if w.dw) the
//                                      // density kernel dW/dr for the grad-h term
// The pair quantities are symmetrised over the two softening lengths as in GADGET-2 and Phantom
// (Price & Monaghan 2007, eq. 20): phi_ij = [phi(r,h_i) + phi(r,h_j)] / 2, and likewise dphi/dr.
namespace orbita::gravity {

// Which optional pair quantities a caller needs (skipped ones are returned as 0).
struct Want {
  bool phi = true;  // the potential
  bool dw = false;  // dW/dr, for the grad-h term
};

// Plain Newtonian point masses: phi = -1/r everywhere, pairs at r = 0 contribute nothing.
struct NewtonianSoftening {
  double support = 0.0;
  double phi0(double) const { return 0.0; }
  double dwdr(double, double) const { return 0.0; }
  void inner(double r, double, Want, double& phi, double& dphidr, double& dwdr) const {
    phi = -1.0 / r;
    dphidr = 1.0 / (r * r);
    dwdr = 0.0;
  }
};

// phi(r,h), dphi/dr and dW/dr for any r > 0: the policy inside the support, Newtonian outside.
template <class S>
inline void softened(const S& s, double r, double h, Want w, double& phi, double& dphidr,
                     double& dwdr) {
  if (r < s.support * h) {
    s.inner(r, h, w, phi, dphidr, dwdr);
  } else {
    phi = -1.0 / r;
    dphidr = 1.0 / (r * r);
    dwdr = 0.0;
  }
}

}  // namespace orbita::gravity
