kind: modes
modes: {pitch_angle_deg: "90"}
plots: !custom true
#--set modes.pitch_angle_deg=!!str 5
#--set foo.bar=1
