#pragma once
// The cell as the transfer solvers take it, built once per job and shared by every thread: the
// obstacle planes and, in a robot cell with solid obstacles or self-collision, the collision
// model (FCL geometries, pairs, motion bounds) made from the Cell. A job without a cell carries
// its planes alone and is solved exactly as before.
#include <memory>
#include <vector>

#include "solvers/collision/collision_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct CellModel {
  std::vector<PlaneObstacle> planes;
  std::shared_ptr<const CollisionModel> collision;  // null: planes only
  bool checks_collision() const { return collision != nullptr; }
  // The whole cell as data (what the viewer draws and results.h5 records): the collision model's
  // cell, or the planes alone.
  Cell description() const {
    if (collision) return collision->cell();
    Cell cell;
    cell.planes = planes;
    return cell;
  }
};

}  // namespace robotour
