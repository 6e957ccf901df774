// The speech capture format (docs/capture-format.md): one folder per person,
// for real captures and the synthetic corpus alike.
//
//   capture.yaml     orator_speech_capture: 1, name, synthetic, fps, units: cm, the takes'
//                    texts and frame counts, and the names of the files below (person: the
//                    synthetic id); written last, so a folder without it is not a capture
//   neutral.obj      the neutral face in the head template's topology: its v lines in the
//                    template's vertex order; f lines, if any, must be the template's faces
//   dot_sites.csv    dot,name,vertex: the template vertex under each dot (Fig. 9)
//   dots.csv         take,frame,<name>.x,<name>.y,<name>.z,...: one row per frame, takes in
//                    order, frames from 0 at the stated fps, positions in cm in the neutral
//                    face's frame
//   visemes.csv      take,frame,viseme (optional): a viseme name (speech/viseme.h) per frame
//   parameters.csv   take,frame,jaw_opening,...,upper_lip_raise (optional): the ground-truth
//                    articulation of a synthetic capture
// Files are written to a temporary name and renamed. Reading checks everything against the
// template and throws CaptureFileError naming the file, line and field.
#pragma once

#include "template/head_template.h"
#include "visemes/capture_csv.h"
#include "visemes/capture_data.h"

#include <filesystem>
#include <vector>

namespace orator::rig {

// Creates `folder` if missing; `head` gives neutral.obj its faces. Throws std::invalid_argument for a capture that
// cannot be written consistently (frames with another dot count, labels or truth on only some frames, a dot name with a
// comma or blank), std::runtime_error naming a file that cannot be written.
void writeCapture(const std::filesystem::path& folder, const PersonCapture& capture, const HeadTemplate& head);
PersonCapture readCapture(const std::filesystem::path& folder, const HeadTemplate& head);

// A corpus: one capture folder per person under `root`, named after the person.
void writeCaptureCorpus(const std::filesystem::path& root, const std::vector<PersonCapture>& corpus,
                        const HeadTemplate& head);
// Every subfolder of `root` holding a capture.yaml, in name order.
std::vector<PersonCapture> readCaptureCorpus(const std::filesystem::path& root, const HeadTemplate& head);

}  // namespace orator::rig
