"""`virtual_lab`: the executable. Its node's modules take seconds to load (the leg model's numba
kernel), and a launch that shuts down at start-up sends Ctrl-C meanwhile: that exits quietly,
as Ctrl-C does once the node runs (lab_node.main)."""
import sys


def main(args=None):
    try:
        from servobot_lab import lab_node  # rclpy and numba: seconds, interruptible
    except KeyboardInterrupt:
        return 130
    return lab_node.main(args)


if __name__ == '__main__':
    sys.exit(main())
