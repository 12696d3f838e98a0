# classify: plate type from colours and shape (golden/fixed/classify_q.py, firmware/src/classify.c).
# Float reference: golden/plate/classify.py (classify_plate) and golden/plate/colour.py (pixel classes); the plate
# types themselves are in plates.yaml (generated from golden/plates.py). tests/test_fw_classify.py checks every
# integer here against the float constants it stands for.
q_formats:
  - {name: classify_conf, type: s32, frac_bits: 16, unit: "1", meaning: "confidence and background share, 0..1"}
  - {name: classify_log, type: s32, frac_bits: 24, unit: "1", meaning: "natural logs (of aspect ratios, lengths) and the score exponents E = 0.5 (ln(a / a_p) / sigma)^2 + d^2 / (4 sigma_c^2) (int64 where a sum)"}
  - {name: classify_exp, type: s32, frac_bits: 30, unit: "1", meaning: "exp(-E) terms, the ln series' z and the posterior's denominator (int64: a sum of up to plates_count terms <= 1)"}
enums:
  - name: classify_status
    meaning: "outcome of pfcw_classify_plate (golden.plate.classify.PlateClassifyError split by cause)"
    values:
      - {name: ok, value: 0, meaning: "classified: plate, confidence valid"}
      - {name: bad_input, value: 1, meaning: "null pointer, region not a plates_region, ROI size or stride invalid, box not ordered, coordinate beyond CORNERS_MAX_COORD, fx or fy outside (0, POSE_MAX_FOCAL_PX] or (v - cy) fx / fy beyond classify_ray_max_bits"}
      - {name: out_of_image, value: 2, meaning: "no sample point lies inside the ROI"}
      - {name: degenerate, value: 3, meaning: "corners do not form a rectangle's image, zero height or zero width"}
      - {name: no_candidate, value: 4, meaning: "the table has no plate type with this background colour (never with the built-in table)"}
  - name: classify_pixel
    meaning: "pixel colour class (golden.plate.colour.PixelClass)"
    values:
      - {name: other, value: 0, meaning: "grey or a hue outside the bands"}
      - {name: blue, value: 1, meaning: "hue in [classify_blue_lo_deg, classify_blue_hi_deg)"}
      - {name: yellow, value: 2, meaning: "hue in [classify_yellow_lo_deg, classify_yellow_hi_deg)"}
      - {name: green, value: 3, meaning: "hue in [classify_green_lo_deg, classify_green_hi_deg)"}
      - {name: white, value: 4, meaning: "low chroma and max >= classify_white_min"}
      - {name: dark, value: 5, meaning: "max < classify_dark_max"}
dsp_constants:
  - {name: classify_grid_u, value: 24, meaning: "sample grid: points along the plate (golden GRID[0]) ..."}
  - {name: classify_grid_v, value: 8, meaning: "... and across it (GRID[1])"}
  - {name: classify_u_lo_pm, value: 100, meaning: "grid from this / 1000 of the width ..."}
  - {name: classify_u_hi_pm, value: 900, meaning: "... to this / 1000 (both included, evenly spaced)"}
  - {name: classify_v_lo_pm, value: 150, meaning: "grid from this / 1000 of the height ..."}
  - {name: classify_v_hi_pm, value: 850, meaning: "... to this / 1000"}
  - {name: classify_dark_max, value: 60, meaning: "dark: max(R, G, B) below this"}
  - {name: classify_white_min, value: 100, meaning: "white: max at least this ..."}
  - {name: classify_white_chroma, value: 30, meaning: "... and chroma below this or below max / classify_white_rel_inv"}
  - {name: classify_white_rel_inv, value: 5, meaning: "WHITE_REL = 1 / this (0.2)"}
  - {name: classify_yellow_lo_deg, value: 30, meaning: "yellow hue band, degrees, lower bound included"}
  - {name: classify_yellow_hi_deg, value: 72, meaning: "upper bound excluded"}
  - {name: classify_green_lo_deg, value: 72, meaning: "green hue band"}
  - {name: classify_green_hi_deg, value: 175, meaning: "upper bound excluded"}
  - {name: classify_blue_lo_deg, value: 190, meaning: "blue hue band"}
  - {name: classify_blue_hi_deg, value: 265, meaning: "upper bound excluded"}
  - {name: classify_coloured_weight_x2, value: 3, meaning: "background vote: twice COLOURED_WEIGHT (1.5) per coloured pixel ..."}
  - {name: classify_white_weight_x2, value: 2, meaning: "... and twice 1 per white pixel"}
  - {name: classify_share_full_pm, value: 500, meaning: "confidence factor min(1, share / this / 1000)"}
  - {name: classify_sigma_quad_pm, value: 200, meaning: "ln-aspect sigma x 1000: corners without a camera (ASPECT_SIGMA_QUAD)"}
  - {name: classify_sigma_camera_pm, value: 100, meaning: "... corners with a camera (ASPECT_SIGMA_CAMERA)"}
  - {name: classify_sigma_box_pm, value: 350, meaning: "... a box (ASPECT_SIGMA_BOX)"}
  - {name: classify_char_sigma, value: 60, meaning: "character colour RGB distance scale (CHAR_SIGMA)"}
  - {name: classify_ln2_q30, value: 744261118, meaning: "ln 2 in classify_exp (Q30), rounded"}
  - {name: classify_ln_terms, value: 7, meaning: "ln(m), m in [1, 2): 2 atanh(z), z = (m - 1) / (m + 1) < 1/3, odd powers to z^13 (error < 1e-8)"}
  - {name: classify_exp_terms, value: 12, meaning: "exp(-r), r in [0, ln 2): Taylor terms to r^12 / 12! (error < 1e-10)"}
  - {name: classify_max_log_q24, value: 134217728, meaning: "|ln(measured / nominal aspect)| is clamped to this (classify_log, 8: a factor 2981, where every likelihood is 0 anyway) so the squares stay in int64"}
  - {name: classify_ray_max_bits, value: 30, meaning: "rectangle_aspect rays fx (x, y, 1) = (u - cx, (v - cy) fx / fy, fx) in corners_coord (Q16 px) below 2^this: their products with the normalised triangle areas (< 2^30) stay below 2^61"}
messages:
  - name: classify_result
    meaning: "pfcw_classify_result_t: every field int32, in this order (the tests compare it byte for byte with the twin)"
    bytes: 48
    fields:
      - {name: status, offset: 0, type: s32, meaning: "classify_status"}
      - {name: plate, offset: 4, type: s32, meaning: "plates_key of the winner (0 unless ok)"}
      - {name: confidence, offset: 8, type: s32, meaning: "classify_conf: min(1, share / 0.5) x posterior x sqrt(aspect likelihood) (0 unless ok)"}
      - {name: samples, offset: 12, type: s32, meaning: "grid points inside the ROI"}
      - {name: background, offset: 16, type: s32, meaning: "classify_pixel of the background vote's winner"}
      - {name: bg_count, offset: 20, type: s32, meaning: "samples of that class"}
      - {name: character, offset: 24, type: s32, meaning: "classify_pixel of the character class (the largest other clear class)"}
      - {name: char_count, offset: 28, type: s32, meaning: "samples of that class (0: no character colour, its likelihood is 1)"}
      - {name: log_aspect, offset: 32, type: s32, meaning: "classify_log: ln of the measured aspect (width / height)"}
      - {name: candidates, offset: 36, type: s32, meaning: "plate types scored"}
      - {name: posterior, offset: 40, type: s32, meaning: "classify_conf: the winner's share of the scores"}
      - {name: fx_flags, offset: 44, type: s32, meaning: "fx_status flags OR-ed over the run"}
