// rigid_ground.hpp — the Structure of a road without a bridge (a pavement experiment): no
// coordinates and no deck, so no tyre is ever on it and every tyre rides on the profile alone.
#pragma once

#include "vbi/bridge/structure.hpp"

namespace vbi {

class RigidGround : public Structure {
 public:
  int ndof() const override { return 0; }
  const Eigen::SparseMatrix<double>& M() const override { return empty_; }
  const Eigen::SparseMatrix<double>& C() const override { return empty_; }
  const Eigen::SparseMatrix<double>& K() const override { return empty_; }
  bool diagonal() const override { return true; }
  double length() const override { return 0.0; }
  void Shape(double, double, ShapeRow& row) const override {
    row.idx.resize(0);
    row.N.resize(0);
    row.dN.resize(0);
  }
  std::string Describe() const override { return "rigid ground (no bridge)"; }

 private:
  Eigen::SparseMatrix<double> empty_;
};

}  // namespace vbi
