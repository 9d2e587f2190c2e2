# A team of two robots evolved together, as published by the evolver (the elite team).

uint8 STAGE_APPROACH=1   # Stage 1: each population's approach cycle, robot alone
uint8 STAGE_TEAM=2       # Stage 2: the push cycles, under the team fitness

string SCHEME_PAL="pal"                  # punctuated anytime learning: all k^2 pairs at punctuated generations
string SCHEME_PAL_SAMPLED="pal-sampled"  # PAL whose punctuated test meets a random sample of partners
string SCHEME_CCA="cca"                  # Potter & De Jong: partner is the other population's current best
string SCHEME_SINGLE="single"            # Luke & Spector: one population of two-robot chromosomes
string SCHEME_RANDOM="random"            # a random partner each generation

Chromosome robot_a       # Controller of robot A (robot == ROBOT_A)
Chromosome robot_b       # Controller of robot B (robot == ROBOT_B)
float64 fitness          # Team fitness, (x - 125)(y - 125) of the box's final centre, 0..15625
uint8 stage              # STAGE_APPROACH or STAGE_TEAM
uint32 generation        # Generation of the stage in which this team was found, from 0
string partner_scheme    # One of the SCHEME_* values
