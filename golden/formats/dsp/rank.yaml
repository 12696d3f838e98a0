# rank: the plate/no-plate decision and ranking of the FPGA candidates (golden/plate/rank.py, the selection of
# golden/detect.py dsp_side): golden/fixed/rank_q.py + firmware/src/rank.c, with the character-row evidence
# (golden/plate/charrow.py) in golden/fixed/charrow_q.py + firmware/src/charrow.c.
# The float constants of golden.plate.charrow are written here as exact integer ratios (num / den) so that
# every comparison is a cross-multiplication; tests/test_fw_rank.py checks each against the float module.
q_formats:
  - {name: rank_score, type: s32, frac_bits: 16, unit: "1", meaning: "evidence terms and the weighted total, 0..1"}
  - {name: rank_log, type: s32, frac_bits: 30, unit: "1", meaning: "natural logarithms and exponents of the aspect evidence (ln, exp(-y))"}
  - {name: rank_count, type: s32, frac_bits: 16, unit: "1", meaning: "medians of per-row counts (transitions, turning points) and of blob heights (px): halves are exact"}
enums:
  - name: rank_charrow_status
    meaning: "outcome of pfcw_charrow_row and the other character-row entry points"
    values:
      - {name: ok, value: 0, meaning: "evidence computed (n_chars may be 0: no row)"}
      - {name: bad_input, value: 1, meaning: "null pointer, box not inside the ROI or not ordered, stride below 3 x width"}
      - {name: too_large, value: 2, meaning: "the search image exceeds RANK_MAX_ROI_W / RANK_MAX_SEARCH_PIXELS (the work area) or the ROI the frame limits MAX_WIDTH / MAX_HEIGHT; golden has no such limit"}
      - {name: too_many_labels, value: 3, meaning: "a level's labelling needed more than RANK_MAX_LABELS provisional labels; golden has no such limit"}
  - name: rank_status
    meaning: "outcome of pfcw_rank_score: golden.plate.rank.RankStatus, plus the firmware's own limits"
    values:
      - {name: ok, value: 0, meaning: "scored (the plate decision may be no)"}
      - {name: bad_input, value: 1, meaning: "NULL pointer, box not x0 <= x1, y0 <= y1, frame or window size invalid, window not inside the frame"}
      - {name: out_of_image, value: 2, meaning: "box does not overlap the frame"}
      - {name: too_small, value: 3, meaning: "box below RANK_MIN_W x RANK_MIN_H after clipping"}
      - {name: outside_window, value: 4, meaning: "a region the score reads (character search ROI, a corner ROI, the fitted plate, the plate box) lies outside the pixels given; golden reads the whole frame"}
      - {name: work_limit, value: 5, meaning: "the character search or a corner fit exceeded its work area (charrow TOO_LARGE / TOO_MANY_LABELS, corners TOO_LARGE)"}
  - name: rank_colour_class
    meaning: "per-pixel colour class (golden.plate.colour.PixelClass)"
    values:
      - {name: other, value: 0, meaning: "grey, or a hue outside the plate bands"}
      - {name: blue, value: 1, meaning: "hue in [190, 265) deg"}
      - {name: yellow, value: 2, meaning: "hue in [30, 72) deg"}
      - {name: green, value: 3, meaning: "hue in [72, 175) deg"}
      - {name: white, value: 4, meaning: "chroma below max(30, max / 5) and max >= 100"}
      - {name: dark, value: 5, meaning: "max < 60"}
dsp_constants:
  - {name: RANK_MIN_W, value: 8, meaning: "RankParams.min_w: narrower clipped boxes are TOO_SMALL"}
  - {name: RANK_MIN_H, value: 4, meaning: "RankParams.min_h"}
  - {name: RANK_SMALL_W, value: 44, meaning: "RankParams.small_w: narrower boxes take their character evidence from strokes"}
  - {name: RANK_OVERSIZE_W_PM, value: 1600, meaning: "RankParams.oversize[0]: a box this many times wider than its character row ..."}
  - {name: RANK_OVERSIZE_H_PM, value: 3000, meaning: "... or this many times taller is also fitted around the row"}
  - {name: RANK_BAND_GROW_X_PM, value: 100, meaning: "RankParams.band_grow[0]: the row grown by ceil(this / 1000 of its width) ..."}
  - {name: RANK_BAND_GROW_Y_PM, value: 300, meaning: "... and ceil(this / 1000 of its height)"}
  - {name: RANK_ROW_TRUST_HEIGHT_PX, value: 10, meaning: "RankParams.row_trust_height_px"}
  - {name: RANK_W_CHAR_PM, value: 350, meaning: "RankParams.w_char, per mille (the weights' sum is the divisor of the total)"}
  - {name: RANK_W_BORDER_PM, value: 200, meaning: "RankParams.w_border, per mille"}
  - {name: RANK_W_COLOUR_PM, value: 150, meaning: "RankParams.w_colour, per mille"}
  - {name: RANK_W_TRANSITIONS_PM, value: 100, meaning: "RankParams.w_transitions, per mille"}
  - {name: RANK_W_ASPECT_PM, value: 100, meaning: "RankParams.w_aspect, per mille"}
  - {name: RANK_W_FILL_PM, value: 100, meaning: "RankParams.w_fill, per mille"}
  - {name: RANK_ASPECT_LO_PM, value: 1500, meaning: "RankParams.aspect_range[0], per mille: box w / h of plates ..."}
  - {name: RANK_ASPECT_HI_PM, value: 6500, meaning: "... aspect_range[1], per mille"}
  - {name: RANK_ASPECT_SPREAD_PM, value: 350, meaning: "rank._range_evidence spread (log distance), per mille"}
  - {name: RANK_CHARS_LO, value: 4, meaning: "RankParams.chars_range: row members that count as full evidence ..."}
  - {name: RANK_CHARS_HI, value: 12, meaning: "... up to this many"}
  - {name: RANK_CHARS_MISS_PM, value: 400, meaning: "rank._chars_evidence: each member missing or extra costs this per mille"}
  - {name: RANK_TRANSITIONS_NONE_PM, value: 3000, meaning: "RankParams.transitions_none (per mille of a transition per row)"}
  - {name: RANK_TRANSITIONS_FULL_PM, value: 12000, meaning: "RankParams.transitions_full (per mille)"}
  - {name: RANK_SMALL_STROKES_NONE_PM, value: 2000, meaning: "RankParams.small_strokes[0] (per mille of a turn per row)"}
  - {name: RANK_SMALL_STROKES_FULL_PM, value: 6000, meaning: "RankParams.small_strokes[1]"}
  - {name: RANK_UNFITTED_STROKES_NONE_PM, value: 4000, meaning: "RankParams.small_strokes_unfitted[0]"}
  - {name: RANK_UNFITTED_STROKES_FULL_PM, value: 10000, meaning: "RankParams.small_strokes_unfitted[1]"}
  - {name: RANK_COLOUR_NONE_PM, value: 100, meaning: "colour term: plate-coloured share that is no evidence ..."}
  - {name: RANK_COLOUR_FULL_PM, value: 500, meaning: "... and full evidence"}
  - {name: RANK_FILL_NONE_PM, value: 150, meaning: "fill term: component pixels over box area that is no evidence ..."}
  - {name: RANK_FILL_FULL_PM, value: 500, meaning: "... and full evidence"}
  - {name: RANK_MIN_CHAR_PM, value: 500, meaning: "RankParams.min_char: the plate decision, char_row evidence at least this"}
  - {name: RANK_MIN_SCORE_PM, value: 350, meaning: "rank_candidates min_score"}
  - {name: RANK_REL_THRESHOLD_PM, value: 500, meaning: "rank_candidates rel_threshold (of the best total)"}
  - {name: RANK_SAME_PLATE_IOU_PM, value: 500, meaning: "golden.detect.SAME_PLATE_IOU: a lower-ranked winner whose box overlaps a kept one this much (IoU) is a second record of it"}
  - {name: RANK_RANK_FACTOR, value: 4, meaning: "golden.detect.dsp_side ranks up to this many times max_plates before the overlap merge"}
  - {name: RANK_DARK_MAX, value: 60, meaning: "colour.DARK_MAX"}
  - {name: RANK_WHITE_MIN, value: 100, meaning: "colour.WHITE_MIN"}
  - {name: RANK_WHITE_CHROMA, value: 30, meaning: "colour.WHITE_CHROMA"}
  - {name: RANK_WHITE_REL_PM, value: 200, meaning: "colour.WHITE_REL, per mille"}
  - {name: RANK_YELLOW_LO_DEG, value: 30, meaning: "colour.HUE_BANDS yellow [lo, hi) degrees"}
  - {name: RANK_YELLOW_HI_DEG, value: 72, meaning: "see RANK_YELLOW_LO_DEG"}
  - {name: RANK_GREEN_LO_DEG, value: 72, meaning: "colour.HUE_BANDS green"}
  - {name: RANK_GREEN_HI_DEG, value: 175, meaning: "see RANK_GREEN_LO_DEG"}
  - {name: RANK_BLUE_LO_DEG, value: 190, meaning: "colour.HUE_BANDS blue"}
  - {name: RANK_BLUE_HI_DEG, value: 265, meaning: "see RANK_BLUE_LO_DEG"}
  - {name: RANK_LN2_Q30, value: 744261118, meaning: "ln 2 in rank_log (Q30), rounded"}
  - {name: RANK_EXP_TERMS, value: 12, meaning: "Taylor terms of exp(-r), 0 <= r < ln 2 (error below 2^-30)"}
  - {name: RANK_MAX_ROI_W, value: 1024, meaning: "widest character-search image (pixels, after the block means of tall boxes)"}
  - {name: RANK_MAX_SEARCH_PIXELS, value: 8192, meaning: "largest character-search image (uint8 plane in the work area): LINK_ROI_MAX_PIXELS, the largest ROI the link carries (the vector suite's photo candidates need up to 45570, a 294 x 155 one: TOO_LARGE here)"}
  - {name: RANK_MAX_LABELS, value: 512, meaning: "provisional labels per binary image (a new label at each pixel whose four earlier neighbours are background); stats are kept per provisional label; the vector suite needs up to 257"}
  - {name: RANK_N_LEVELS, value: 6, meaning: "charrow.N_LEVELS: thresholds evenly spaced between the box's 2nd and 98th grey percentiles"}
  - {name: RANK_LEVEL_LO_PCT, value: 2, meaning: "lower percentile of the threshold spread"}
  - {name: RANK_LEVEL_HI_PCT, value: 98, meaning: "upper percentile of the threshold spread"}
  - {name: RANK_MIN_HEIGHT_PX, value: 5, meaning: "charrow.MIN_HEIGHT_PX"}
  - {name: RANK_MIN_HEIGHT_NUM, value: 1, meaning: "charrow.MIN_HEIGHT = num / den of the box height (0.2)"}
  - {name: RANK_MIN_HEIGHT_DEN, value: 5, meaning: "see RANK_MIN_HEIGHT_NUM"}
  - {name: RANK_MAX_HEIGHT_NUM, value: 13, meaning: "charrow.MAX_HEIGHT = num / den (1.3)"}
  - {name: RANK_MAX_HEIGHT_DEN, value: 10, meaning: "see RANK_MAX_HEIGHT_NUM"}
  - {name: RANK_CENTRE_SLACK_NUM, value: 1, meaning: "charrow.CENTRE_SLACK = num / den box heights (0.25)"}
  - {name: RANK_CENTRE_SLACK_DEN, value: 4, meaning: "see RANK_CENTRE_SLACK_NUM"}
  - {name: RANK_MIN_WIDTH_NUM, value: 2, meaning: "charrow.MIN_WIDTH = num / den of the blob height (0.08)"}
  - {name: RANK_MIN_WIDTH_DEN, value: 25, meaning: "see RANK_MIN_WIDTH_NUM"}
  - {name: RANK_MAX_WIDTH_NUM, value: 6, meaning: "charrow.MAX_WIDTH = num / den (1.2)"}
  - {name: RANK_MAX_WIDTH_DEN, value: 5, meaning: "see RANK_MAX_WIDTH_NUM"}
  - {name: RANK_MIN_FILL_NUM, value: 3, meaning: "charrow.MIN_FILL = num / den of the blob's bounding box (0.12)"}
  - {name: RANK_MIN_FILL_DEN, value: 25, meaning: "see RANK_MIN_FILL_NUM"}
  - {name: RANK_HEIGHT_RATIO_NUM, value: 133, meaning: "charrow.HEIGHT_RATIO = num / den (1.33)"}
  - {name: RANK_HEIGHT_RATIO_DEN, value: 100, meaning: "see RANK_HEIGHT_RATIO_NUM"}
  - {name: RANK_PITCH_MIN_NUM, value: 2, meaning: "charrow.PITCH_MIN = num / den character heights (0.4)"}
  - {name: RANK_PITCH_MIN_DEN, value: 5, meaning: "see RANK_PITCH_MIN_NUM"}
  - {name: RANK_PITCH_MAX_NUM, value: 8, meaning: "charrow.PITCH_MAX = num / den (1.6)"}
  - {name: RANK_PITCH_MAX_DEN, value: 5, meaning: "see RANK_PITCH_MAX_NUM"}
  - {name: RANK_STEP_DY_NUM, value: 2, meaning: "charrow.STEP_DY = num / den character heights (0.4)"}
  - {name: RANK_STEP_DY_DEN, value: 5, meaning: "see RANK_STEP_DY_NUM"}
  - {name: RANK_MIN_MEDIAN_WIDTH_NUM, value: 3, meaning: "charrow.MIN_MEDIAN_WIDTH = num / den (0.3)"}
  - {name: RANK_MIN_MEDIAN_WIDTH_DEN, value: 10, meaning: "see RANK_MIN_MEDIAN_WIDTH_NUM"}
  - {name: RANK_MAX_BLOBS, value: 64, meaning: "charrow.MAX_BLOBS: character-like blobs kept per binary image (the largest)"}
  - {name: RANK_MIDDLE_NUM, value: 1, meaning: "charrow.MIDDLE = num / den of the box height gives the transitions (0.5)"}
  - {name: RANK_MIDDLE_DEN, value: 2, meaning: "see RANK_MIDDLE_NUM"}
  - {name: RANK_MIN_TRANSITIONS, value: 3, meaning: "charrow.MIN_TRANSITIONS: fewer per middle row in every third of the box, no search"}
  - {name: RANK_MIN_CONTRAST, value: 20, meaning: "band_transitions: the Otsu classes' means differ by at least this (grey levels)"}
  - {name: RANK_STROKE_REL_NUM, value: 1, meaning: "charrow.STROKE_REL = num / den of the 10..90 percentile spread (0.25)"}
  - {name: RANK_STROKE_REL_DEN, value: 4, meaning: "see RANK_STROKE_REL_NUM"}
  - {name: RANK_STROKE_MIN_LEVELS, value: 12, meaning: "charrow.STROKE_MIN_LEVELS (grey levels)"}
  - {name: RANK_STROKE_LO_PCT, value: 10, meaning: "stroke_extrema: lower percentile of the spread"}
  - {name: RANK_STROKE_HI_PCT, value: 90, meaning: "stroke_extrema: upper percentile of the spread"}
  - {name: RANK_MAX_SEARCH_HEIGHT, value: 40, meaning: "charrow.MAX_SEARCH_HEIGHT: taller boxes are searched at 1 / (height // this) resolution"}
messages:
  - name: rank_score
    meaning: "pfcw_rank_score_t without its corner result: every field int32, in this order"
    bytes: 64
    fields:
      - {name: status, offset: 0, type: s32, meaning: "rank_status"}
      - {name: total, offset: 4, type: s32, meaning: "weighted evidence (rank_score)"}
      - {name: char_row, offset: 8, type: s32, meaning: "char_row term (rank_score)"}
      - {name: border, offset: 12, type: s32, meaning: "border term: the kept fit's corners_quality, 0 unless OK"}
      - {name: colour, offset: 16, type: s32, meaning: "colour term (rank_score)"}
      - {name: transitions, offset: 20, type: s32, meaning: "transitions term (rank_score)"}
      - {name: aspect, offset: 24, type: s32, meaning: "aspect term (rank_score)"}
      - {name: fill, offset: 28, type: s32, meaning: "fill term (rank_score)"}
      - {name: n_chars, offset: 32, type: s32, meaning: "members of the character row"}
      - {name: plate, offset: 36, type: s32, meaning: "the plate decision, 0 or 1"}
      - {name: box_x0, offset: 40, type: s32, meaning: "plate box, frame pixels, inclusive"}
      - {name: box_y0, offset: 44, type: s32, meaning: "plate box top"}
      - {name: box_x1, offset: 48, type: s32, meaning: "plate box right"}
      - {name: box_y1, offset: 52, type: s32, meaning: "plate box bottom"}
      - {name: fitted, offset: 56, type: s32, meaning: "1 if the corner result below holds a fit attempt (its status says whether it fitted), 0 if none was made"}
      - {name: strokes, offset: 60, type: s32, meaning: "stroke count used by a small box (rank_count), 0 otherwise"}
  - name: rank_charrow
    meaning: "pfcw_charrow_t: every field int32, in this order (the tests compare it byte for byte with the twin)"
    bytes: 44
    fields:
      - {name: status, offset: 0, type: s32, meaning: "rank_charrow_status"}
      - {name: n_chars, offset: 4, type: s32, meaning: "members of the best row (0: none)"}
      - {name: x0, offset: 8, type: s32, meaning: "row box, ROI pixels (0 .. -1 when there is no row)"}
      - {name: y0, offset: 12, type: s32, meaning: "row box top"}
      - {name: x1, offset: 16, type: s32, meaning: "row box right (inclusive)"}
      - {name: y1, offset: 20, type: s32, meaning: "row box bottom (inclusive)"}
      - {name: height, offset: 24, type: s32, meaning: "median member height, px (rank_count)"}
      - {name: polarity, offset: 28, type: s32, meaning: "+1 characters brighter than the background, -1 darker, 0 no row"}
      - {name: transitions, offset: 32, type: s32, meaning: "median binary transitions per middle row of the box (rank_count)"}
      - {name: factor, offset: 36, type: s32, meaning: "search resolution divisor (1: full; height // RANK_MAX_SEARCH_HEIGHT)"}
      - {name: labels, offset: 40, type: s32, meaning: "most provisional labels any binary image needed (the work-area bound)"}
