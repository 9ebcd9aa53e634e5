#pragma once
// How well a score separates out-of-set samples (positives) from known ones (negatives), higher
// meaning "more likely out of set": the area under the ROC curve (the Mann-Whitney statistic,
// ties counted half) and the share of positives detected at the threshold that flags at most a
// given share of negatives (the out-of-set literature's TPR at a fixed FPR; Hendrycks and
// Gimpel, ICLR 2017).

#include <vector>

namespace millimap {

// P(score of a random positive > score of a random negative) + P(tie) / 2; 0.5 when either set
// is empty.
double Auroc(const std::vector<double>& positives, const std::vector<double>& negatives);

// The largest share of positives whose score exceeds a threshold t such that at most
// `max_false_rate` of the negatives exceed t. 0 when there are no positives.
double DetectionAtFalseRate(const std::vector<double>& positives,
                            const std::vector<double>& negatives, double max_false_rate);

}  // namespace millimap
