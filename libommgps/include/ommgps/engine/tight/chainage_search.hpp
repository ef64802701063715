#pragma once
// Where on the route is the vehicle, before anything is known (ALGORITHMS.md 12,
// initialisation): a discrete Bayes filter over a grid of chainages. Each epoch the
// posterior moves by the odometer step, blurred by its uncertainty, and takes the epoch's
// robust cost at every cell. The filter starts once one mode holds most of the mass; a route
// that passes the same street twice keeps two modes until the motion tells them apart.

#include <cstddef>
#include <functional>
#include <vector>

namespace ommgps::engine {

class ChainageSearch {
 public:
  // Cells of size cell (m; larger where the span would need more than 4 million) over
  // [s_min, s_max] (m, 3D chainage), uniform prior.
  ChainageSearch(double s_min, double s_max, double cell);

  // The vehicle moved by ds (m) with a sigma (m): shift and Gaussian blur.
  void move(double ds, double sigma);
  // Adds -cost(s) to the log posterior of every cell, s its centre. cost is a negative
  // log-likelihood (up to a constant). It is taken first once per block of kBlockCells, then
  // cell by cell only in the blocks within kRefineMargin of the best: elsewhere the block's
  // one cost stands for its cells, whose posterior is then below e^-kRefineMargin of the
  // mode's, less the cost's spread over a block (2-6 on the sample routes' first epochs).
  // On a long route that is most blocks: the start-up search of the 154 km benchmark route
  // refines 60 of its 19276 blocks, and so takes 1 cost in 8.
  void observe(const std::function<double(double s)>& cost);

  double mode() const;  // m, the cell of the highest posterior
  // The posterior mass within +-halfwidth (m) of s, and its mean and sigma there.
  struct Peak {
    double mass = 0.0, mean = 0.0, sigma = 0.0;
  };
  Peak peak(double s, double halfwidth) const;
  int observations() const { return observations_; }

 private:
  double centre(std::size_t i) const { return s_min_ + (static_cast<double>(i) + 0.5) * cell_; }
  void normalise();

  static constexpr std::size_t kBlockCells = 8;
  static constexpr double kRefineMargin = 60.0;  // log-likelihood

  double s_min_, cell_;
  std::vector<double> p_;  // probabilities, summing to 1
  std::vector<double> scratch_;
  std::vector<double> block_best_;  // each block's highest log posterior, from its one cost
  int observations_ = 0;
};

}  // namespace ommgps::engine
