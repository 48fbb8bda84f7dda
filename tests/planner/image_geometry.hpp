#pragma once
// A geometry whose images say what they are, for loop tests with a scripted
// backend: grasp pre-image i at (l, o) is {0, l, o, i}, its post-image
// {1, l, o, i}; PLACE is the reverse pairing, as in motion::World.
#include <cstddef>
#include <string>
#include <vector>

#include <ltlmp/planner/synergistic.hpp>

namespace ltlmp::test {

class ImageGeometry : public planner::Geometry {
 public:
  using Configuration = motion::Configuration;
  ImageGeometry(std::size_t locations, std::size_t objects, int images = 2) : pre_(locations), post_(locations) {
    for (std::size_t l = 0; l < locations; ++l)
      for (std::size_t o = 0; o < objects; ++o) {
        std::vector<Configuration> a, b;
        for (int i = 0; i < images; ++i) {
          a.push_back({0.0, double(l), double(o), double(i)});
          b.push_back({1.0, double(l), double(o), double(i)});
        }
        pre_[l].push_back(a);
        post_[l].push_back(b);
      }
  }
  Configuration start() const override { return {-1, -1, -1, -1}; }
  const std::vector<Configuration>& pre_images(motion::Action a, std::size_t l, std::size_t o) const override {
    return a == motion::Action::grasp ? pre_[l][o] : post_[l][o];
  }
  const std::vector<Configuration>& post_images(motion::Action a, std::size_t l, std::size_t o) const override {
    return a == motion::Action::grasp ? post_[l][o] : pre_[l][o];
  }
  std::vector<std::string> joint_names() const override { return {"a", "l", "o", "i"}; }
  // No images for (l, o), as motion::World has for an unreachable pair.
  void drop(std::size_t l, std::size_t o) {
    pre_[l][o].clear();
    post_[l][o].clear();
  }

 private:
  std::vector<std::vector<std::vector<Configuration>>> pre_, post_;
};

}  // namespace ltlmp::test
