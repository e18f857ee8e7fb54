<mujoco model="mjsnap phi=0.75 psi=0.15 N=48">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 0" integrator="Euler" cone="elliptic"
          impratio="100" solver="Newton" iterations="100" tolerance="1e-10"
          noslip_iterations="10" noslip_tolerance="1e-10">
    <flag midphase="disable" island="disable"/>
  </option>
  <size memory="4M"/>
  <default>
    <pair condim="3" solref="0.004 1" solimp="0.9 0.9 0.0001" solreffriction="0.4 1"/>
    <default class="shell">
      <geom type="capsule" size="0.0131578947368" contype="0" conaffinity="0" condim="3"
            friction="0 0 0" mass="0" rgba="0.95 0.55 0.15 1"/>
    </default>
    <default class="mass">
      <geom type="capsule" size="0.0131578947368" contype="0" conaffinity="0" friction="0 0 0" group="3"/>
    </default>
    <default class="bend">
      <joint type="hinge" axis="0 0 1" springref="0" ref="0"
             armature="0.0001" damping="0.02"/>
    </default>
    <default class="obstacle">
      <geom contype="0" conaffinity="1" condim="3" priority="1" solref="0.004 1"
            solimp="0.9 0.9 0.0001"/>
    </default>
    <default class="paired">
      <geom contype="0" conaffinity="0"/>
    </default>
  </default>
  <worldbody>
    <geom name="pin_left" type="capsule" size="0.005"
          fromto="-0.462184373037 -0.0160813818153 -0.3 -0.462184373037 -0.0160813818153 0.3" class="paired" rgba="0.3 0.3 0.35 1"/>
    <geom name="pin_right" type="capsule" size="0.005"
          fromto="0.462184373037 -0.0160813818153 -0.3 0.462184373037 -0.0160813818153 0.3" class="paired" rgba="0.3 0.3 0.35 1"/>
    <body name="indenter" mocap="true" pos="0 1.66127120011 0">
      <geom name="indenter_left" type="plane" pos="-1.2280972451 -0.05 0" zaxis="0 -1 0"
            size="1.2280972451 0.3 0.1" class="paired" rgba="0.5 0.7 0.9 0.6"/>
      <geom name="indenter_right" type="plane" pos="1.2280972451 -0.05 0" zaxis="0 -1 0"
            size="1.2280972451 0.3 0.1" class="paired" rgba="0.5 0.7 0.9 0.6"/>
    </body>
    <body name="link_r0" pos="0 -0.108993475812 0" euler="0 0 0.0533594254317">
      <joint name="root_x" type="slide" axis="1 0 0" damping="0.02"/>
      <joint name="root_y" type="slide" axis="0 1 0" damping="0.02"/>
      <joint name="root_rz" type="hinge" axis="0 0 1" damping="0.02"/>
      <geom name="link_r0" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
      <geom name="link_r0_f0" class="shell" fromto="0 0 0 0.0355485706176 -0.00126510121477 0"/>
      <geom name="link_r0_f1" class="shell" fromto="0.0355485706176 -0.00126510121477 0 0.0711196452997 -0.00126510121477 0"/>
      <geom name="link_r0_f2" class="shell" fromto="0.0711196452997 -0.00126510121477 0 0.106668215917 0 0"/>
      <body name="link_r1" pos="0.106668215917 0 0" euler="0 0 0.106718850863">
        <joint name="hinge_r1" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
        <geom name="link_r1" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
        <geom name="link_r1_f0" class="shell" fromto="0 0 0 0.0355485706176 -0.00126510121477 0"/>
        <geom name="link_r1_f1" class="shell" fromto="0.0355485706176 -0.00126510121477 0 0.0711196452997 -0.00126510121477 0"/>
        <geom name="link_r1_f2" class="shell" fromto="0.0711196452997 -0.00126510121477 0 0.106668215917 0 0"/>
        <body name="link_r2" pos="0.106668215917 0 0" euler="0 0 0.106718850863">
          <joint name="hinge_r2" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
          <geom name="link_r2" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
          <geom name="link_r2_f0" class="shell" fromto="0 0 0 0.0355485706176 -0.00126510121477 0"/>
          <geom name="link_r2_f1" class="shell" fromto="0.0355485706176 -0.00126510121477 0 0.0711196452997 -0.00126510121477 0"/>
          <geom name="link_r2_f2" class="shell" fromto="0.0711196452997 -0.00126510121477 0 0.106668215917 0 0"/>
          <body name="link_r3" pos="0.106668215917 0 0" euler="0 0 0.106718850863">
            <joint name="hinge_r3" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
            <geom name="link_r3" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
            <geom name="link_r3_f0" class="shell" fromto="0 0 0 0.0355485706176 -0.00126510121477 0"/>
            <geom name="link_r3_f1" class="shell" fromto="0.0355485706176 -0.00126510121477 0 0.0711196452997 -0.00126510121477 0"/>
            <geom name="link_r3_f2" class="shell" fromto="0.0711196452997 -0.00126510121477 0 0.106668215917 0 0"/>
            <body name="link_r4" pos="0.106668215917 0 0" euler="0 0 0.0977229200169">
              <joint name="hinge_r4" class="bend" stiffness="10.2330139114" damping="0.0409320556458"/>
              <geom name="link_r4" class="mass" fromto="0 0 0 0.0886978878125 0 0" mass="0.0886978878125"/>
              <geom name="link_r4_f0" class="shell" fromto="0 0 0 0.029561651339 -0.000874560452738 0"/>
              <geom name="link_r4_f1" class="shell" fromto="0.029561651339 -0.000874560452738 0 0.0591362364735 -0.000874560452738 0"/>
              <geom name="link_r4_f2" class="shell" fromto="0.0591362364735 -0.000874560452738 0 0.0886978878125 0 0"/>
              <body name="link_r5" pos="0.0886978878125 0 0" euler="0 0 0.0928001287318">
                <joint name="hinge_r5" class="bend" stiffness="10.7758471208" damping="0.043103388483"/>
                <geom name="link_r5" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                <geom name="link_r5_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                <geom name="link_r5_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                <geom name="link_r5_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                <body name="link_r6" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                  <joint name="hinge_r6" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                  <geom name="link_r6" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                  <geom name="link_r6_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                  <geom name="link_r6_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                  <geom name="link_r6_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                  <body name="link_r7" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                    <joint name="hinge_r7" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                    <geom name="link_r7" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                    <geom name="link_r7_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                    <geom name="link_r7_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                    <geom name="link_r7_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                    <body name="link_r8" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                      <joint name="hinge_r8" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                      <geom name="link_r8" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                      <geom name="link_r8_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                      <geom name="link_r8_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                      <geom name="link_r8_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                      <body name="link_r9" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                        <joint name="hinge_r9" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                        <geom name="link_r9" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                        <geom name="link_r9_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                        <geom name="link_r9_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                        <geom name="link_r9_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                        <body name="link_r10" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                          <joint name="hinge_r10" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                          <geom name="link_r10" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                          <geom name="link_r10_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                          <geom name="link_r10_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                          <geom name="link_r10_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                          <body name="link_r11" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                            <joint name="hinge_r11" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                            <geom name="link_r11" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                            <geom name="link_r11_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                            <geom name="link_r11_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                            <geom name="link_r11_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                            <body name="link_r12" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                              <joint name="hinge_r12" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                              <geom name="link_r12" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                              <geom name="link_r12_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                              <geom name="link_r12_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                              <geom name="link_r12_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                              <body name="link_r13" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                <joint name="hinge_r13" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                <geom name="link_r13" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                <geom name="link_r13_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                <geom name="link_r13_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                <geom name="link_r13_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                <body name="link_r14" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                  <joint name="hinge_r14" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                  <geom name="link_r14" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                  <geom name="link_r14_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                  <geom name="link_r14_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                  <geom name="link_r14_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                  <body name="link_r15" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                    <joint name="hinge_r15" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                    <geom name="link_r15" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                    <geom name="link_r15_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                    <geom name="link_r15_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                    <geom name="link_r15_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                    <body name="link_r16" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                      <joint name="hinge_r16" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                      <geom name="link_r16" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                      <geom name="link_r16_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                      <geom name="link_r16_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                      <geom name="link_r16_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                      <body name="link_r17" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                        <joint name="hinge_r17" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                        <geom name="link_r17" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                        <geom name="link_r17_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                        <geom name="link_r17_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                        <geom name="link_r17_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                        <body name="link_r18" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                          <joint name="hinge_r18" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                          <geom name="link_r18" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                          <geom name="link_r18_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                          <geom name="link_r18_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                          <geom name="link_r18_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                          <body name="link_r19" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                            <joint name="hinge_r19" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                            <geom name="link_r19" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                            <geom name="link_r19_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                            <geom name="link_r19_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                            <geom name="link_r19_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                            <body name="link_r20" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                              <joint name="hinge_r20" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                              <geom name="link_r20" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                              <geom name="link_r20_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                              <geom name="link_r20_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                              <geom name="link_r20_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                              <body name="link_r21" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                                <joint name="hinge_r21" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                <geom name="link_r21" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                <geom name="link_r21_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                                <geom name="link_r21_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                                <geom name="link_r21_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                                <body name="link_r22" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                                  <joint name="hinge_r22" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                  <geom name="link_r22" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                  <geom name="link_r22_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                                  <geom name="link_r22_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                                  <geom name="link_r22_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                                  <body name="link_r23" pos="0.0968353935523 0 0" euler="0 0 0.0968732682931">
                                                    <joint name="hinge_r23" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                    <geom name="link_r23" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                    <geom name="link_r23_f0" class="shell" fromto="0 0 0 0.0322728535179 -0.00104248796342 0"/>
                                                    <geom name="link_r23_f1" class="shell" fromto="0.0322728535179 -0.00104248796342 0 0.0645625400344 -0.00104248796342 0"/>
                                                    <geom name="link_r23_f2" class="shell" fromto="0.0645625400344 -0.00104248796342 0 0.0968353935523 0 0"/>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="link_l0" pos="0 0 0" euler="0 0 3.03487380273">
        <joint name="hinge_l0" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
        <geom name="link_l0" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
        <geom name="link_l0_f0" class="shell" fromto="0 0 0 0.0355485706176 0.00126510121477 0"/>
        <geom name="link_l0_f1" class="shell" fromto="0.0355485706176 0.00126510121477 0 0.0711196452997 0.00126510121477 0"/>
        <geom name="link_l0_f2" class="shell" fromto="0.0711196452997 0.00126510121477 0 0.106668215917 0 0"/>
          <body name="link_l1" pos="0.106668215917 0 0" euler="0 0 -0.106718850863">
            <joint name="hinge_l1" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
            <geom name="link_l1" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
            <geom name="link_l1_f0" class="shell" fromto="0 0 0 0.0355485706176 0.00126510121477 0"/>
            <geom name="link_l1_f1" class="shell" fromto="0.0355485706176 0.00126510121477 0 0.0711196452997 0.00126510121477 0"/>
            <geom name="link_l1_f2" class="shell" fromto="0.0711196452997 0.00126510121477 0 0.106668215917 0 0"/>
            <body name="link_l2" pos="0.106668215917 0 0" euler="0 0 -0.106718850863">
              <joint name="hinge_l2" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
              <geom name="link_l2" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
              <geom name="link_l2_f0" class="shell" fromto="0 0 0 0.0355485706176 0.00126510121477 0"/>
              <geom name="link_l2_f1" class="shell" fromto="0.0355485706176 0.00126510121477 0 0.0711196452997 0.00126510121477 0"/>
              <geom name="link_l2_f2" class="shell" fromto="0.0711196452997 0.00126510121477 0 0.106668215917 0 0"/>
              <body name="link_l3" pos="0.106668215917 0 0" euler="0 0 -0.106718850863">
                <joint name="hinge_l3" class="bend" stiffness="9.37041574108" damping="0.0374816629643"/>
                <geom name="link_l3" class="mass" fromto="0 0 0 0.106668215917 0 0" mass="0.106668215917"/>
                <geom name="link_l3_f0" class="shell" fromto="0 0 0 0.0355485706176 0.00126510121477 0"/>
                <geom name="link_l3_f1" class="shell" fromto="0.0355485706176 0.00126510121477 0 0.0711196452997 0.00126510121477 0"/>
                <geom name="link_l3_f2" class="shell" fromto="0.0711196452997 0.00126510121477 0 0.106668215917 0 0"/>
                <body name="link_l4" pos="0.106668215917 0 0" euler="0 0 -0.0977229200169">
                  <joint name="hinge_l4" class="bend" stiffness="10.2330139114" damping="0.0409320556458"/>
                  <geom name="link_l4" class="mass" fromto="0 0 0 0.0886978878125 0 0" mass="0.0886978878125"/>
                  <geom name="link_l4_f0" class="shell" fromto="0 0 0 0.029561651339 0.000874560452738 0"/>
                  <geom name="link_l4_f1" class="shell" fromto="0.029561651339 0.000874560452738 0 0.0591362364735 0.000874560452738 0"/>
                  <geom name="link_l4_f2" class="shell" fromto="0.0591362364735 0.000874560452738 0 0.0886978878125 0 0"/>
                  <body name="link_l5" pos="0.0886978878125 0 0" euler="0 0 -0.0928001287318">
                    <joint name="hinge_l5" class="bend" stiffness="10.7758471208" damping="0.043103388483"/>
                    <geom name="link_l5" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                    <geom name="link_l5_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                    <geom name="link_l5_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                    <geom name="link_l5_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                    <body name="link_l6" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                      <joint name="hinge_l6" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                      <geom name="link_l6" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                      <geom name="link_l6_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                      <geom name="link_l6_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                      <geom name="link_l6_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                      <body name="link_l7" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                        <joint name="hinge_l7" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                        <geom name="link_l7" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                        <geom name="link_l7_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                        <geom name="link_l7_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                        <geom name="link_l7_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                        <body name="link_l8" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                          <joint name="hinge_l8" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                          <geom name="link_l8" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                          <geom name="link_l8_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                          <geom name="link_l8_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                          <geom name="link_l8_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                          <body name="link_l9" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                            <joint name="hinge_l9" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                            <geom name="link_l9" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                            <geom name="link_l9_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                            <geom name="link_l9_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                            <geom name="link_l9_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                            <body name="link_l10" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                              <joint name="hinge_l10" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                              <geom name="link_l10" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                              <geom name="link_l10_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                              <geom name="link_l10_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                              <geom name="link_l10_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                              <body name="link_l11" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                <joint name="hinge_l11" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                <geom name="link_l11" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                <geom name="link_l11_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                <geom name="link_l11_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                <geom name="link_l11_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                <body name="link_l12" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                  <joint name="hinge_l12" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                  <geom name="link_l12" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                  <geom name="link_l12_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                  <geom name="link_l12_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                  <geom name="link_l12_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                  <body name="link_l13" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                    <joint name="hinge_l13" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                    <geom name="link_l13" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                    <geom name="link_l13_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                    <geom name="link_l13_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                    <geom name="link_l13_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                    <body name="link_l14" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                      <joint name="hinge_l14" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                      <geom name="link_l14" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                      <geom name="link_l14_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                      <geom name="link_l14_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                      <geom name="link_l14_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                      <body name="link_l15" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                        <joint name="hinge_l15" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                        <geom name="link_l15" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                        <geom name="link_l15_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                        <geom name="link_l15_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                        <geom name="link_l15_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                        <body name="link_l16" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                          <joint name="hinge_l16" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                          <geom name="link_l16" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                          <geom name="link_l16_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                          <geom name="link_l16_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                          <geom name="link_l16_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                          <body name="link_l17" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                            <joint name="hinge_l17" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                            <geom name="link_l17" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                            <geom name="link_l17_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                            <geom name="link_l17_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                            <geom name="link_l17_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                            <body name="link_l18" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                              <joint name="hinge_l18" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                              <geom name="link_l18" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                              <geom name="link_l18_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                              <geom name="link_l18_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                              <geom name="link_l18_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                              <body name="link_l19" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                                <joint name="hinge_l19" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                <geom name="link_l19" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                <geom name="link_l19_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                                <geom name="link_l19_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                                <geom name="link_l19_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                                <body name="link_l20" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                                  <joint name="hinge_l20" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                  <geom name="link_l20" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                  <geom name="link_l20_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                                  <geom name="link_l20_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                                  <geom name="link_l20_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                                  <body name="link_l21" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                                    <joint name="hinge_l21" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                    <geom name="link_l21" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                    <geom name="link_l21_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                                    <geom name="link_l21_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                                    <geom name="link_l21_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                                    <body name="link_l22" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                                      <joint name="hinge_l22" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                      <geom name="link_l22" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                      <geom name="link_l22_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                                      <geom name="link_l22_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                                      <geom name="link_l22_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                                      <body name="link_l23" pos="0.0968353935523 0 0" euler="0 0 -0.0968732682931">
                                                        <joint name="hinge_l23" class="bend" stiffness="10.3227651717" damping="0.0412910606866"/>
                                                        <geom name="link_l23" class="mass" fromto="0 0 0 0.0968353935523 0 0" mass="0.0968353935523"/>
                                                        <geom name="link_l23_f0" class="shell" fromto="0 0 0 0.0322728535179 0.00104248796342 0"/>
                                                        <geom name="link_l23_f1" class="shell" fromto="0.0322728535179 0.00104248796342 0 0.0645625400344 0.00104248796342 0"/>
                                                        <geom name="link_l23_f2" class="shell" fromto="0.0645625400344 0.00104248796342 0 0.0968353935523 0 0"/>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="indenter_left" geom2="link_l0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_left" geom2="link_l23_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="indenter_right" geom2="link_r23_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_r23_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_left" geom2="link_l23_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_r23_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l0_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l0_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l0_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l1_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l1_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l1_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l2_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l2_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l2_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l3_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l3_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l3_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l4_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l4_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l4_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l5_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l5_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l5_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l6_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l6_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l6_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l7_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l7_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l7_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l8_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l8_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l8_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l9_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l9_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l9_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l10_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l10_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l10_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l11_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l11_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l11_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l12_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l12_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l12_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l13_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l13_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l13_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l14_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l14_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l14_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l15_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l15_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l15_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l16_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l16_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l16_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l17_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l17_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l17_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l18_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l18_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l18_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l19_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l19_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l19_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l20_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l20_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l20_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l21_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l21_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l21_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l22_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l22_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l22_f2" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l23_f0" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l23_f1" friction="0.2 0.2 0 0 0"/>
    <pair geom1="pin_right" geom2="link_l23_f2" friction="0.2 0.2 0 0 0"/>
  </contact>
</mujoco>
