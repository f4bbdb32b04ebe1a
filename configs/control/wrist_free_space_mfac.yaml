# The paper's sine in free space with the paper's inner loop (wrist_mfac.yaml): the
# baseline of the cascade's free-space figures.
include: [wrist_mfac.yaml]
