// find_guide() for the multi-arm abstraction with 2-word nodes (built at
// 1, 2, 4 and 16 words: dispatch.hpp).
#include <ltlmp/product/guide_search.hpp>

namespace ltlmp::product {
template Guide<typename Product<abstraction::BasicMultiArm<abstraction::NodeWords<2>>>::state_type> find_guide(
    const Product<abstraction::BasicMultiArm<abstraction::NodeWords<2>>>&, const GuideOptions&);
}  // namespace ltlmp::product
