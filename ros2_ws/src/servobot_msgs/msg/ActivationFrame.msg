# One activation sent to the ServoBot's BASIC Stamp II: the twelve servo positions, held for
# one pulse of about 25 ms.
#
# Bit layout (the paper's order): written as a 12-character string, character 2*leg is leg's
# vertical servo and character 2*leg+1 its horizontal servo; legs 0, 2, 4 are the right side
# front to back, legs 1, 3, 5 the left side. As an integer the string's first character is
# bit 11 (MSB). 1 = full forward (vertical: lifted), 0 = full back.
# The paper's examples: 0b001000000000 lifts the front left leg (leg 1);
# 0b000001000000 drives the second right leg's (leg 2) horizontal servo.

uint16 SERVO_MASK=4095   # The twelve servo bits

std_msgs/Header header   # Stamp: when the frame was sent to the Stamp
uint8 robot              # Chromosome.ROBOT_A or Chromosome.ROBOT_B
uint16 servos            # The twelve servo bits, 0..4095 (see layout above)
uint8 pulse              # Index of this frame within its gait cycle, 0..28
uint8 gait               # Gait index of the cycle this frame belongs to, 0..31 (as Gene.turn)
uint8 speed              # Its speed level, 0..3 (as Gene.speed)
