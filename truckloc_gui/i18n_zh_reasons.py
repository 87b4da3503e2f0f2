"""Simplified Chinese for the refusal reasons, device messages and the figures that are words,
kept apart from the window's texts (``i18n_zh``) as data for ``i18n_build``."""

# ruff: noqa: E501  (keys are the exact source strings; splitting them would hide them)

# The refusal reasons and device messages (core.reasons): English template -> Chinese template
# with the same {named} figures. The window formats the translated template with the figures.
ZH_CN_REASONS: dict[str, str] = {
    "Too few points on the {panel} panel ({inliers}, need {need}) to trust its line.": "{panel}板上的点太少（{inliers} 个，至少需要 {need} 个），无法可靠拟合其直线。",
    "The {panel} panel is not one straight face: only {percent:.0f}% of its points fit a line.": "{panel}板不是一个平直的面：只有 {percent:.0f}% 的点落在一条直线上。",
    "The {panel} panel is not straight enough (line RMS {rms_cm:.1f} cm, limit {limit_cm:.1f} cm).": "{panel}板不够平直（直线均方根 {rms_cm:.1f} cm，上限 {limit_cm:.1f} cm）。",
    "The {panel} panel runs to the edge of the parking rectangle; its far end is not seen.": "{panel}板一直延伸到停车区域边缘，看不到它的远端。",
    "Only {percent:.0f}% of the {panel} panel is visible; something hides it.": "{panel}板只有 {percent:.0f}% 可见，有物体遮挡。",
    "The {panel} panel bulges by {bulge_cm:.0f} cm; the truck is deformed.": "{panel}板鼓出 {bulge_cm:.0f} cm，车厢已变形。",
    "The side and rear panels meet at {angle:.1f} deg, not at a right angle; the panels were not found reliably.": "侧板与后板的夹角为 {angle:.1f} 度，不是直角；未能可靠找到车厢板。",
    "The measured compartment length {length:.2f} m is outside {lo}..{hi} m.": "测得的车厢长度 {length:.2f} m 超出 {lo}..{hi} m 范围。",
    "The measured compartment width {width:.2f} m is outside {lo}..{hi} m.": "测得的车厢宽度 {width:.2f} m 超出 {lo}..{hi} m 范围。",
    "The compartment reaches outside the parking rectangle; the truck is not parked in it.": "车厢超出了停车区域，车辆没有停在区域内。",
    "The {panel} panel goes on past the end found {end:.2f} m from the rear corner ({percent:.0f}% of its points continue there); its end is not certain.": "{panel}板在距后角 {end:.2f} m 处找到的端点之后仍在延续（{percent:.0f}% 的点继续延伸），其端点不确定。",
    "The side panel's end found by the walk ({walk:.2f} m from the rear) and the front panel's inner face ({face:.2f} m with the panel thickness) disagree by {apart_cm:.0f} cm (tolerance {tol_cm:.0f} cm); the compartment's end is not certain.": "沿侧板找到的端点（距后部 {walk:.2f} m）与前板内侧面（计入板厚为 {face:.2f} m）相差 {apart_cm:.0f} cm（容差 {tol_cm:.0f} cm），车厢端点不确定。",
    "The side panel's top edge changes by {step_cm:.0f} cm {at:.2f} m from the rear and stays so up to the end found {before:.2f} m on: the side may run on into a cab or a load close in front; the compartment's end is not certain.": "侧板顶边在距后部 {at:.2f} m 处变化了 {step_cm:.0f} cm，并一直保持到 {before:.2f} m 之后找到的端点：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。",
    "A wall at panel height crosses the compartment {at:.2f} m from the rear, {before:.2f} m before the end found: the side panel may run on into a cab or a load close in front; the compartment's end is not certain.": "在距后部 {at:.2f} m 处（找到的端点之前 {before:.2f} m）有一道与车厢板同高的墙横穿车厢：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。",
    "A wall facing the scanner crosses the compartment {at:.2f} m from the rear, {before:.2f} m before the end found: the side panel may run on into a cab or a load close in front; the compartment's end is not certain.": "在距后部 {at:.2f} m 处（找到的端点之前 {before:.2f} m）有一道面向扫描仪的墙横穿车厢：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。",
    "Rays from the scanner passed through the {wall} panel found, {at:.2f} m from its corner ({percent:.0f}% of the rays that reached it there, limit {limit:.0f}%): no panel stands there; the compartment is not where it was found.": "扫描仪的光线在距角点 {at:.2f} m 处穿过了找到的{wall}板（到达该处的光线中 {percent:.0f}% 穿过，上限 {limit:.0f}%）：那里没有车厢板，车厢不在找到的位置。",
    "The rear panel should be seen from inside (rear far) but the scanner stands behind it; the layout does not match this truck.": "后板应从车厢内侧看到（后部在远端），但扫描仪位于其后方；布局设置与此车不符。",
    "The side panel runs on {step_cm:.1f} cm behind the rear panel's line, more than its thickness ({rim_cm:.1f} cm at its top rim); the rear corners are not certain.": "侧板越过后板直线 {step_cm:.1f} cm，超过板厚（顶沿处 {rim_cm:.1f} cm），后角不确定。",
    "The rear panel is seen only from inside and its thickness could not be measured (one of its two estimates found no points); the rear corners are not certain.": "后板只能从内侧看到，无法测量其厚度（两种估计之一没有找到点），后角不确定。",
    "The rear panel is seen only from inside and its thickness could not be measured consistently ({rough_cm:.1f} cm against {edge_cm:.1f} cm, tolerance {tol_cm:.0f} cm).": "后板只能从内侧看到，其厚度测量结果不一致（{rough_cm:.1f} cm 与 {edge_cm:.1f} cm，容差 {tol_cm:.0f} cm）。",
    "The measured panel thickness {thickness_cm:.1f} cm is outside {lo_cm:.0f}..{hi_cm:.0f} cm; the rear corners are not certain.": "测得的板厚 {thickness_cm:.1f} cm 超出 {lo_cm:.0f}..{hi_cm:.0f} cm 范围，后角不确定。",
    "The scan is too sparse to judge: {found:.1f} returns per square degree over the parking rectangle, the method is validated from {need:.0f}; check the scan's duration and the scanner's settings.": "扫描点太稀疏，无法判断：停车区域内每平方度只有 {found:.1f} 个回波，本方法在 {need:.0f} 个及以上才经过验证；请检查扫描时长和扫描仪设置。",
    "No side panel was found in the parking rectangle.": "在停车区域内没有找到侧板。",
    "No rear panel was found in the parking rectangle.": "在停车区域内没有找到后板。",
    "The side and rear panel lines are parallel; the panels were not found.": "侧板与后板的直线平行，未能找到车厢板。",
    "The compartment ({length:.2f} x {width:.2f} m) is too small for a sampling margin of {margin} m.": "车厢（{length:.2f} x {width:.2f} m）太小，无法留出 {margin} m 的扦样边距。",
    "Someone may be on the load: a person-sized shape stands {height:.1f} m above the grain inside the compartment; nothing is sampled until it is clear.": "货物上可能有人：车厢内有一个人形物体高出粮面 {height:.1f} m；在其离开之前不进行扦样。",
    "The floor's height is not known: the scanned side panel's lower edge was not seen; set [sampling] floor_height in the site file.": "车厢底板高度未知：没有看到所扫描侧板的下沿；请在场地文件中设置 [sampling] floor_height。",
    "Sampling point {point} ({pattern}) cannot be placed {clearance:.2f} m clear of what stands above the grain anywhere in its cell; the plan is refused.": "扦样点 {point}（{pattern}）在其单元内的任何位置都无法与粮面上方的物体保持 {clearance:.2f} m 的距离；作业计划被拒绝。",
    "The grain surface under sampling point {point} ({pattern}) was not seen anywhere in its cell; the plan is refused.": "在扦样点 {point}（{pattern}）的单元内任何位置都没有看到粮面；作业计划被拒绝。",
    "There is no grain deeper than {depth:.2f} m above the floor's clearance under sampling point {point} ({pattern}) anywhere in its cell; the plan is refused.": "在扦样点 {point}（{pattern}）的单元内任何位置，底板安全距离以上的粮层都不超过 {depth:.2f} m；作业计划被拒绝。",
    "The compartment looks empty: no grain deeper than {depth:.2f} m above the floor's clearance was seen; nothing to sample.": "车厢看起来是空的：没有看到底板安全距离以上超过 {depth:.2f} m 的粮层；无需扦样。",
    # device errors (hardware.modbus_line, hardware.lidar.receiver)
    "{device}: cannot open {port}: {detail}; check the cable and the port name ('truckloc ports' lists them)": "{device}：无法打开 {port}：{detail}；请检查电缆和端口名称（“truckloc ports”可列出端口）",
    "{device}: cannot open {port}: {detail} (a Linux pseudo-terminal refuses even/odd parity: use parity N); check the cable and the port name ('truckloc ports' lists them)": "{device}：无法打开 {port}：{detail}（Linux 伪终端不接受奇偶校验，请用校验位 N）；请检查电缆和端口名称（“truckloc ports”可列出端口）",
    "{device}: cannot open {port} ({detail}); check the cable and the port name ('truckloc ports' lists them)": "{device}：无法打开 {port}（{detail}）；请检查电缆和端口名称（“truckloc ports”可列出端口）",
    "{device}: cannot open {port}; check the cable, the port name ('truckloc ports' lists them) and that no other program holds it": "{device}：无法打开 {port}；请检查电缆、端口名称（“truckloc ports”可列出端口），并确认没有其他程序占用该端口",
    "{device}: no valid answer within {timeout:g} s on {port}": "{device}：在 {port} 上 {timeout:g} 秒内没有有效应答",
    "no LiDAR packet on UDP port {port} for {timeout:g} s: check the sensor's power, cable and that it sends to this computer's address": "UDP 端口 {port} 上 {timeout:g} 秒内没有收到激光雷达数据包：请检查传感器的电源、电缆，并确认它发送到本机地址",
}

# Words a message quotes as figures (a panel's name, a device's name), said in Chinese too.
ZH_CN_FIGURES: dict[str, str] = {
    "side": "侧",
    "rear": "后",
    "front": "前",
    "arm controller": "机械臂控制器",
    "motor drive": "电机驱动器",
    "simulated arm": "模拟机械臂",
    "random": "随机",
    "stratified": "分层随机",
    "five-point": "五点法",
    "grid": "网格",
    "custom": "自定义",
}
