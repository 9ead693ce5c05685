"""TMP interface: symbolic tasks to grasps, IK targets and motion queries; acknowledgements back."""
