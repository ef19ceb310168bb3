#include "vsnav/vision/feature_matcher.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <cstdint>
#include <cstring>
#include <opencv2/flann.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

cv::Ptr<cv::DescriptorMatcher> make_matcher(MatcherKind kind, DescriptorType type) {
  if (kind == MatcherKind::brute_force) {
    return cv::BFMatcher::create(type == DescriptorType::binary_hamming ? cv::NORM_HAMMING : cv::NORM_L2);
  }
  if (type == DescriptorType::binary_hamming) {
    // LSH: 12 tables of 20-bit keys, multi-probe level 2 (FLANN's recommendation for binary descriptors).
    return cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::LshIndexParams>(12, 20, 2),
                                              cv::makePtr<cv::flann::SearchParams>(64));
  }
  // 4 randomized k-d trees, 64 leaves checked per query.
  return cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::KDTreeIndexParams>(4),
                                            cv::makePtr<cv::flann::SearchParams>(64));
}

// Exact 2-nearest-neighbour search in Hamming distance, descriptors packed in 64-bit words. The distance
// is accumulated in stages of 128 bits (16 bytes), coarse to fine in FREAK's order, and a candidate is
// dropped as soon as its partial distance reaches the current second-best: the rest of the string can
// only add to it, so the result is exactly brute force's (the FREAK paper's cascade, without its
// approximate thresholds). The popcount instruction is used where the CPU has it (GCC's target clones
// pick the version at load time).
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__)
#define VSNAV_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#define VSNAV_ALWAYS_INLINE inline __attribute__((always_inline))  // into each clone, with its instructions
#else
#define VSNAV_POPCNT_CLONES
#define VSNAV_ALWAYS_INLINE inline
#endif

// `Words` > 0: the descriptor length known at compile time (ORB, BRIEF: 4; BRISK, FREAK: 8), so that the
// stages unroll; 0: any length, given by `words`.
template <int Words>
VSNAV_ALWAYS_INLINE void hamming_two_nearest_kernel(const std::uint64_t* queries, int query_count, const std::uint64_t* references,
                                       int reference_count, int words, std::vector<std::vector<cv::DMatch>>& nearest) {
  constexpr int kStageWords = 2;  // 128 bits
  const int length = Words > 0 ? Words : words;
  nearest.assign(static_cast<std::size_t>(query_count), {});
  for (int q = 0; q < query_count; ++q) {
    const std::uint64_t* a = queries + static_cast<std::ptrdiff_t>(q) * length;
    int best = INT_MAX;
    int second = INT_MAX;
    int best_index = -1;
    int second_index = -1;
    for (int r = 0; r < reference_count; ++r) {
      const std::uint64_t* b = references + static_cast<std::ptrdiff_t>(r) * length;
      int distance = 0;
      for (int w = 0; w < length && distance < second; w += kStageWords) {
        const int end = std::min(w + kStageWords, length);
        for (int k = w; k < end; ++k) {
          distance += std::popcount(a[k] ^ b[k]);
        }
      }
      if (distance >= second) {
        continue;
      }
      if (distance < best) {
        second = best;
        second_index = best_index;
        best = distance;
        best_index = r;
      } else {
        second = distance;
        second_index = r;
      }
    }
    auto& out = nearest[static_cast<std::size_t>(q)];
    if (best_index >= 0) {
      out.emplace_back(q, best_index, static_cast<float>(best));
    }
    if (second_index >= 0) {
      out.emplace_back(q, second_index, static_cast<float>(second));
    }
  }
}

VSNAV_POPCNT_CLONES
void hamming_two_nearest(const std::uint64_t* queries, int query_count, const std::uint64_t* references,
                         int reference_count, int words, std::vector<std::vector<cv::DMatch>>& nearest) {
  if (words == 4) {
    hamming_two_nearest_kernel<4>(queries, query_count, references, reference_count, words, nearest);
  } else if (words == 8) {
    hamming_two_nearest_kernel<8>(queries, query_count, references, reference_count, words, nearest);
  } else {
    hamming_two_nearest_kernel<0>(queries, query_count, references, reference_count, words, nearest);
  }
}

// Rows of 8-bit descriptors copied into zero-padded 64-bit words (zero bits add nothing to a distance).
std::vector<std::uint64_t> pack_words(const cv::Mat& descriptors, int words) {
  std::vector<std::uint64_t> packed(static_cast<std::size_t>(descriptors.rows) * static_cast<std::size_t>(words), 0);
  for (int r = 0; r < descriptors.rows; ++r) {
    std::memcpy(packed.data() + static_cast<std::ptrdiff_t>(r) * words, descriptors.ptr<std::uint8_t>(r),
                static_cast<std::size_t>(descriptors.cols));
  }
  return packed;
}

}  // namespace

std::string_view to_string(MatcherKind kind) { return kind == MatcherKind::brute_force ? "brute-force" : "flann"; }

MatcherKind matcher_kind_from_string(std::string_view name) {
  if (name == "brute-force") {
    return MatcherKind::brute_force;
  }
  if (name == "flann") {
    return MatcherKind::flann;
  }
  throw InputError("unknown matcher '" + std::string(name) + "' (expected brute-force or flann)");
}

void MatchParams::validate() const {
  match_parameters().validate(*this, "matching");
}

namespace {

// Which index a feature of Laplacian sign `sign` is searched in (0: negative, 1: positive).
std::size_t sign_group(std::int8_t sign) { return sign > 0 ? 1 : 0; }

// Keeps the two nearest of `into` ∪ {m}.
void keep_two_nearest(std::vector<cv::DMatch>& into, const cv::DMatch& m) {
  into.push_back(m);
  std::sort(into.begin(), into.end(), [](const cv::DMatch& a, const cv::DMatch& b) { return a.distance < b.distance; });
  if (into.size() > 2) {
    into.resize(2);
  }
}

cv::Mat rows_of(const cv::Mat& all, const std::vector<int>& rows) {
  cv::Mat picked(static_cast<int>(rows.size()), all.cols, all.type());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    all.row(rows[k]).copyTo(picked.row(static_cast<int>(k)));
  }
  return picked;
}

}  // namespace

FeatureMatcher::FeatureMatcher(const Features& reference, const MatchParams& params)
    : reference_(reference), params_(params) {
  params_.validate();
  if (reference_.descriptors.empty() || reference_.keypoints.empty()) {
    throw InputError("feature matching: the reference has no features (is the reference image textured?)");
  }
  if (!reference_.laplacian_sign.empty() && reference_.laplacian_sign.size() != reference_.keypoints.size()) {
    throw InputError("feature matching: the reference has a Laplacian sign for some keypoints only");
  }
  // FLANN's k-d trees need float descriptors.
  if (reference_.type == DescriptorType::float_l2 && reference_.descriptors.type() != CV_32F) {
    reference_.descriptors.convertTo(reference_.descriptors, CV_32F);
  }
  if (reference_.type == DescriptorType::binary_hamming && reference_.descriptors.type() != CV_8U) {
    throw InputError("feature matching: binary descriptors must be 8-bit rows");
  }
  words_ = (reference_.descriptors.cols + 7) / 8;
  // One index, or two when the features carry the sign of the Laplacian (SURF): half the comparisons.
  indexes_.resize(reference_.laplacian_sign.empty() ? 1 : 2);
  for (int row = 0; row < reference_.descriptors.rows; ++row) {
    const std::size_t group =
        reference_.laplacian_sign.empty() ? 0 : sign_group(reference_.laplacian_sign[static_cast<std::size_t>(row)]);
    indexes_[group].rows.push_back(row);
  }
  for (Index& index : indexes_) {
    if (index.rows.empty()) {
      continue;
    }
    index.descriptors = indexes_.size() == 1 ? reference_.descriptors : rows_of(reference_.descriptors, index.rows);
    if (params_.matcher == MatcherKind::brute_force && reference_.type == DescriptorType::binary_hamming) {
      index.packed = pack_words(index.descriptors, words_);
      continue;
    }
    index.matcher = make_matcher(params_.matcher, reference_.type);
    index.matcher->add(std::vector<cv::Mat>{index.descriptors});
    index.matcher->train();
  }
}

std::vector<cv::DMatch> FeatureMatcher::match(const Features& current) {
  if (current.keypoints.empty() || current.descriptors.empty()) {
    return {};
  }
  cv::Mat descriptors = current.descriptors;
  if (current.type == DescriptorType::float_l2 && descriptors.type() != CV_32F) {
    descriptors.convertTo(descriptors, CV_32F);
  }
  if (current.type != reference_.type || descriptors.cols != reference_.descriptors.cols ||
      descriptors.type() != reference_.descriptors.type()) {
    throw InputError("feature matching: the current descriptors differ in type or length from the reference's");
  }
  if (!current.laplacian_sign.empty() && current.laplacian_sign.size() != current.keypoints.size()) {
    throw InputError("feature matching: the current features have a Laplacian sign for some keypoints only");
  }
  // With signs on both sides a query is searched only among reference features of its sign; otherwise
  // in every index, the two nearest over all kept.
  const bool gated = indexes_.size() == 2 && !current.laplacian_sign.empty();
  std::vector<std::vector<cv::DMatch>> nearest(static_cast<std::size_t>(descriptors.rows));
  for (std::size_t group = 0; group < indexes_.size(); ++group) {
    const Index& index = indexes_[group];
    std::vector<int> queries;
    for (int q = 0; q < descriptors.rows; ++q) {
      if (!gated || sign_group(current.laplacian_sign[static_cast<std::size_t>(q)]) == group) {
        queries.push_back(q);
      }
    }
    if (queries.empty() || index.rows.empty()) {
      continue;
    }
    const cv::Mat searched = static_cast<int>(queries.size()) == descriptors.rows ? descriptors : rows_of(descriptors, queries);
    std::vector<std::vector<cv::DMatch>> found;
    if (index.matcher) {
      index.matcher->knnMatch(searched, found, 2);
    } else {
      const std::vector<std::uint64_t> packed = pack_words(searched, words_);
      hamming_two_nearest(packed.data(), searched.rows, index.packed.data(), static_cast<int>(index.rows.size()), words_,
                          found);
    }
    for (std::size_t k = 0; k < found.size(); ++k) {
      for (cv::DMatch m : found[k]) {
        m.queryIdx = queries[k];
        m.trainIdx = index.rows[static_cast<std::size_t>(m.trainIdx)];
        m.imgIdx = 0;
        keep_two_nearest(nearest[static_cast<std::size_t>(queries[k])], m);
      }
    }
  }
  std::vector<cv::DMatch> kept;
  for (const auto& candidates : nearest) {
    if (candidates.empty()) {
      continue;
    }
    if (params_.ratio < 1.0 && candidates.size() >= 2 &&
        !(candidates[0].distance < params_.ratio * candidates[1].distance)) {
      continue;
    }
    kept.push_back(candidates[0]);
  }
  if (!params_.cross_check || kept.empty()) {
    return kept;
  }
  // Cross-check: the reference feature's own nearest neighbour among the current features must be the
  // query (exact search from the reference side: the current set changes every frame).
  // With signs, the reference feature's nearest is sought among current features of its own sign.
  const cv::Ptr<cv::BFMatcher> reverse =
      cv::BFMatcher::create(reference_.type == DescriptorType::binary_hamming ? cv::NORM_HAMMING : cv::NORM_L2);
  std::vector<cv::Mat> masks;
  cv::Mat same_sign;
  if (gated) {
    same_sign = cv::Mat(reference_.descriptors.rows, descriptors.rows, CV_8U);
    for (int r = 0; r < same_sign.rows; ++r) {
      for (int c = 0; c < same_sign.cols; ++c) {
        same_sign.at<std::uint8_t>(r, c) = reference_.laplacian_sign[static_cast<std::size_t>(r)] ==
                                                   current.laplacian_sign[static_cast<std::size_t>(c)]
                                               ? 1
                                               : 0;
      }
    }
  }
  std::vector<cv::DMatch> backwards;
  reverse->match(reference_.descriptors, descriptors, backwards, same_sign);
  std::vector<int> nearest_current(static_cast<std::size_t>(reference_.descriptors.rows), -1);
  for (const cv::DMatch& b : backwards) {
    nearest_current[static_cast<std::size_t>(b.queryIdx)] = b.trainIdx;
  }
  std::vector<cv::DMatch> consistent;
  for (const cv::DMatch& m : kept) {
    if (nearest_current[static_cast<std::size_t>(m.trainIdx)] == m.queryIdx) {
      consistent.push_back(m);
    }
  }
  return consistent;
}

}  // namespace vsnav::vision
