# Follower camera on the follower's body (FRD), p_body = R p_camera + t. The paper's
# vertical mount: optical axis forward, image x = body down, image y = body left.
rotation_matrix: [0, 0, 1, 0, -1, 0, 1, 0, 0]
translation_m: [0.10, 0.0, 0.0]
