<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>ArmTransformTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="52" />
        <source>Click three or more reference marks the arm's probe was jogged to, Apply, then type the arm's coordinates of each mark (metres).</source>
        <translation>在点云中点击三个或更多标定标记（机械臂探头点动到过的位置），点“应用”，再输入每个标记的机械臂坐标（米）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="59" />
        <source>residual (mm)</source>
        <translation>残差 (mm)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="68" />
        <source>Fit transform</source>
        <translation>拟合变换</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="69" />
        <source>Use this transform</source>
        <translation>采用此变换</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="96" />
        <source>Enter the arm coordinates of each mark, then Fit.</source>
        <translation>输入每个标记的机械臂坐标，然后点“拟合”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="110" />
        <source>Mark %d has no valid arm coordinates.</source>
        <translation>标记 %d 没有有效的机械臂坐标。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="130" />
        <source>RMS %.1f mm; largest residual %.1f mm at mark %d.</source>
        <translation>均方根 %.1f mm；最大残差 %.1f mm，位于标记 %d。</translation>
    </message>
</context>
<context>
    <name>CloudView</name>
    <message>
        <location filename="../../truckloc_gui/view3d.py" line="385" />
        <source>5 m</source>
        <translation>5 m</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view_style.py" line="49" />
        <source>intensity</source>
        <translation>反射强度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view_style.py" line="52" />
        <source>height (m)</source>
        <translation>高度 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view_style.py" line="54" />
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
</context>
<context>
    <name>Errors</name>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="46" />
        <source>The device</source>
        <translation>该设备</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="49" />
        <source>Arm link lost during sampling</source>
        <translation>扦样中机械臂连接中断</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="51" />
        <source>Check the machine first: it may still be running the plan (%d of %d points were sampled when the link was lost). Then check the arm's cable and power and press Connect.

Details: %s: %s</source>
        <translation>请先检查设备：它可能仍在执行该计划（连接中断时已扦样 %d / %d 个点）。然后检查机械臂的电缆和电源，再点“连接”。

详细信息：%s：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="58" />
        <source>Serial port not found</source>
        <translation>找不到串口</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="59" />
        <source>%s: the serial port %s does not exist on this computer.

Ports on this computer: %s.

%s</source>
        <translation>%s：本机没有串口 %s。

本机的串口：%s。

%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="67" />
        <source>Arm controller does not match the station</source>
        <translation>机械臂控制器与站点设置不符</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="69" />
        <source>Nothing was sent to the arm. This is a setting that does not match, not a fault of the arm: the station file requires depth limits for every point ([arm] depth_block = "required"), and the arm controller's program has no registers for them. A technician either loads the controller program with depth limits, or sets depth_block = "auto" in the station file (the probe's depth is then left to the controller).

Details: %s: %s</source>
        <translation>未向机械臂发送任何内容。这是设置不一致，不是机械臂故障：站点文件要求为每个点发送深度极限（[arm] depth_block = "required"），而机械臂控制器的程序没有对应的寄存器。须由技术员为控制器装入带深度极限的程序，或在站点文件中设置 depth_block = "auto"（此时扦样深度由控制器决定）。

详细信息：%s：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="79" />
        <source>Device disconnected</source>
        <translation>设备已断开</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="81" />
        <source>%s: %s

Check its cable and power, then press Connect and try again.</source>
        <translation>%s：%s

请检查电缆和电源，然后点“连接”并重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="85" />
        <source>Device not answering</source>
        <translation>设备无应答</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="87" />
        <source>%s: %s

Check that it is switched on and that the port settings in the station file are right, then try again.</source>
        <translation>%s：%s

请确认设备已开机、站点文件中的端口设置正确，然后重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="93" />
        <source>Device answered wrongly</source>
        <translation>设备应答错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="95" />
        <source>%s: %s

Check the port, baud rate and unit id in the station file; if it persists, call the maintenance technician.</source>
        <translation>%s：%s

请检查站点文件中的端口、波特率和从站地址；如仍出现，请联系维护技术员。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="101" />
        <source>Device fault</source>
        <translation>设备故障</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="101" />
        <source>%s: %s

Clear the fault on the device, then press Connect and try again.</source>
        <translation>%s：%s

请在设备上清除故障，然后点“连接”并重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="105" />
        <source>Details: %s</source>
        <translation>详细信息：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="110" />
        <source>Cannot use this input</source>
        <translation>无法使用此输入</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="112" />
        <source>%s

Correct the file or value and try again.</source>
        <translation>%s

请修正文件或数值后重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="116" />
        <source>Cannot continue</source>
        <translation>无法继续</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="118" />
        <source>Out of memory</source>
        <translation>内存不足</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="118" />
        <source>Not enough memory; open a scan with fewer points.</source>
        <translation>内存不足；请打开点数更少的扫描。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="123" />
        <source>File or device error</source>
        <translation>文件或设备错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="126" />
        <source>Unexpected error</source>
        <translation>意外错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="126" />
        <source>Something went wrong inside truckloc (%s: %s). The details are in the log file %s. Press Next truck to start over; if it happens again, call the maintenance technician.</source>
        <translation>truckloc 内部出错（%s：%s）。详细信息见日志文件 %s。请点“下一辆车”重新开始；如再次出现，请联系维护技术员。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="134" />
        <source>The parking rectangle does not cover this scan</source>
        <translation>停车区域没有覆盖此次扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="139" />
        <source>The parking rectangle does not cover this scan: no part of a truck stands inside it. Either the truck is parked outside it, or the rectangle was set for another place. A technician sets the rectangle in Technician mode → ROI; then press Locate again.</source>
        <translation>停车区域没有覆盖此次扫描：区域内没有任何车辆部分。可能是车辆停在区域之外，或区域是为别的位置设置的。须由技术员在 技术员模式 → ROI 中设置停车区域，然后再点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="149" />
        <source>A technician sets it in Technician mode → Settings → Serial ports (station file), then presses Apply ports and reconnect.</source>
        <translation>由技术员在 技术员模式 → 设置 → 串口（站点文件）中设置，然后点“应用端口并重新连接”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="158" />
        <source>none found</source>
        <translation>未找到</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="47" />
        <source>Truck id not accepted</source>
        <translation>车牌号/票号不可用</translation>
    </message>
</context>
<context>
    <name>FilesTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="117" />
        <source>Load site file...</source>
        <translation>加载场地文件…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="118" />
        <source>Save site file</source>
        <translation>保存场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="119" />
        <source>Save site file as...</source>
        <translation>场地文件另存为…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="120" />
        <source>Load station file...</source>
        <translation>加载站点文件…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="121" />
        <source>Save station file</source>
        <translation>保存站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="122" />
        <source>Change technician PIN...</source>
        <translation>修改技术员密码…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="123" />
        <source>Site file:</source>
        <translation>场地文件：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="127" />
        <source>Station file:</source>
        <translation>站点文件：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="131" />
        <source>Every save keeps the previous file as &lt;name&gt;.bak.</source>
        <translation>每次保存都会把上一版保留为 &lt;文件名&gt;.bak。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="142" />
        <location filename="../../truckloc_gui/widgets/technician.py" line="149" />
        <source>New PIN</source>
        <translation>新密码</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="143" />
        <source>New technician PIN (4 or more digits):</source>
        <translation>新的技术员密码（4 位或更多数字）：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="149" />
        <source>Repeat the new PIN:</source>
        <translation>再次输入新密码：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="155" />
        <source>PIN not changed: the two entries differ or are not 4+ digits.</source>
        <translation>密码未修改：两次输入不一致或不足 4 位数字。</translation>
    </message>
</context>
<context>
    <name>GroundTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="39" />
        <source>Click three or more points on bare ground around the parking area, then Apply to fit the ground plane.</source>
        <translation>在停车区周围的裸露地面上点击三个或更多点，然后点“应用”拟合地平面。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="44" />
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="124" />
        <source>No fit yet.</source>
        <translation>尚未拟合。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="48" />
        <source>Accept fit</source>
        <translation>接受拟合</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="49" />
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="70" />
        <source>Open or scan a cloud and load a site first.</source>
        <translation>请先打开或扫描点云，并加载场地文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="77" />
        <source>Fitting the ground plane...</source>
        <translation>正在拟合地平面…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="88" />
        <source>Tilt %.2f°, fit RMS %.1f mm over %d points.</source>
        <translation>倾角 %.2f°，拟合均方根 %.1f mm，共 %d 个点。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="95" />
        <source>The fit failed: %s</source>
        <translation>拟合失败：%s</translation>
    </message>
</context>
<context>
    <name>HistoryModel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="153" />
        <source>kept</source>
        <translation>已保留</translation>
    </message>
<message><source>Run</source><translation>作业</translation></message><message><source>Time (UTC)</source><translation>时间 (UTC)</translation></message><message><source>Station</source><translation>站点</translation></message><message><source>Operator</source><translation>操作员</translation></message><message><source>Truck id</source><translation>车牌号/票号</translation></message><message><source>Decision</source><translation>决定</translation></message><message><source>Length (m)</source><translation>长度 (m)</translation></message><message><source>Width (m)</source><translation>宽度 (m)</translation></message><message><source>Seed</source><translation>随机种子</translation></message><message><source>Scan</source><translation>扫描</translation></message></context>
<context>
    <name>HistoryWidget</name>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="163" />
        <source>any</source>
        <translation>不限</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="176" />
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="177" />
        <source>To</source>
        <translation>到</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="186" />
        <source>any outcome</source>
        <translation>任意结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="190" />
        <source>truck id</source>
        <translation>车牌号/票号</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="193" />
        <source>Filter</source>
        <translation>筛选</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="194" />
        <source>Export selected to CSV…</source>
        <translation>导出所选为 CSV…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="195" />
        <source>Open run</source>
        <translation>打开作业</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="216" />
        <source>Length</source>
        <translation>长度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="220" />
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/history_table.py" line="285" />
        <source>%n run(s)</source>
        <translation><numerusform>%n 次作业</numerusform></translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="295" />
        <source>Select the runs to export first.</source>
        <translation>请先选择要导出的作业。</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/history_table.py" line="302" />
        <source>%n run(s) exported to </source>
        <translation><numerusform>已导出 %n 次作业到 </numerusform></translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="307" />
        <source>Export runs</source>
        <translation>导出作业</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="307" />
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
<message><source>sent</source><translation>已发送</translation></message><message><source>refused</source><translation>已拒绝</translation></message><message><source>aborted</source><translation>已中止</translation></message><message><source>located</source><translation>已定位（未发送）</translation></message></context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="48" />
        <source>truckloc — grain truck sampling station</source>
        <translation>truckloc — 粮食车辆扦样站</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="69" />
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="74" />
        <source>Technician</source>
        <translation>技术员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="402" />
        <source>Technician mode needs the history's technician accounts, and the history is not open: %s</source>
        <translation>技术员模式需要历史记录中的技术员账户，但历史记录未打开：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="412" />
        <source>Not signed in: technician mode stays locked.</source>
        <translation>未登录：技术员模式保持锁定。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="475" />
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="160" />
        <location filename="../../truckloc_gui/main_window.py" line="248" />
        <source>Scanner</source>
        <translation>扫描仪</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="165" />
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="124" />
        <source>site: %s</source>
        <translation>场地：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="123" />
        <location filename="../../truckloc_gui/session.py" line="40" />
        <source>(unsaved)</source>
        <translation>（未保存）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="99" />
        <source>Open or scan a cloud and load a site first.</source>
        <translation>请先打开或扫描点云，并加载场地文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="119" />
        <source>simulated</source>
        <translation>模拟</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="140" />
        <source>Finish or abort the current step first.</source>
        <translation>请先完成或中止当前步骤。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="150" />
        <source>Ports applied; save the station file to keep them.</source>
        <translation>端口已应用；保存站点文件以保留设置。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="207" />
        <source>No scanner is configured; load a station file.</source>
        <translation>未配置扫描仪；请加载站点文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="218" />
        <source>Scanning... keep the area clear.</source>
        <translation>正在扫描…请保持区域无人。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="238" />
        <source>Scan complete: %s points. Press Locate.</source>
        <translation>扫描完成：%s 个点。请点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="247" />
        <source>The scan did not complete.</source>
        <translation>扫描未完成。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="253" />
        <source>Scan aborted.</source>
        <translation>扫描已中止。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="264" />
        <source>No site file is loaded; a technician must load one.</source>
        <translation>未加载场地文件；需由技术员加载。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="273" />
        <source>Locating the compartment...</source>
        <translation>正在定位车厢…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="277" />
        <source>Locating: %s</source>
        <translation>定位中：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="49" />
        <source>Refused: %s Ask the driver to re-park, then scan again.</source>
        <translation>拒绝：%s 请司机重新停车，然后再次扫描。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="299" />
        <source>Locate failed.</source>
        <translation>定位失败。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="304" />
        <source>Locate failed: the parking rectangle does not cover this scan. Call a technician: they set it in Technician mode → ROI, then press Locate again.</source>
        <translation>定位失败：停车区域没有覆盖此次扫描。请联系技术员：由其在 技术员模式 → ROI 中设置停车区域，然后再点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="312" />
        <source>The arm is sampling. Keep clear of the arm.</source>
        <translation>机械臂正在扦样，请远离机械臂。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="340" />
        <source>All %d points sampled. Press Next truck.</source>
        <translation>全部 %d 个点已扦样。请点“下一辆车”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="343" />
        <source>Sampling aborted after %d of %d points.</source>
        <translation>扦样已中止：完成 %d / %d 个点。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="348" />
        <source>The arm reported fault %d after %d of %d points; clear it on the arm's panel.</source>
        <translation>机械臂报告故障 %d（完成 %d / %d 个点）；请在机械臂面板上清除。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="358" />
        <source>Stopping the scan...</source>
        <translation>正在停止扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="361" />
        <source>Locate aborted.</source>
        <translation>定位已中止。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="364" />
        <source>Aborting the plan...</source>
        <translation>正在中止扦样计划…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="377" />
        <source>Waiting for a truck.</source>
        <translation>等待车辆。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="475" />
        <source>The arm is sampling. Abort the plan and quit?</source>
        <translation>机械臂正在扦样。中止计划并退出吗？</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/session.py" line="57" />
        <source>(from the simulator)</source>
        <translation>（来自模拟器）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/session.py" line="87" />
        <source>Sampling arm</source>
        <translation>扦样机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/session.py" line="89" />
        <source>Motor drive</source>
        <translation>电机驱动器</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/session.py" line="91" />
        <source>%s port %s does not exist on this computer.</source>
        <translation>%s 的端口 %s 在本机不存在。</translation>
    </message>
</context>
<context>
    <name>OperatorPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="68" />
        <source>1 Scan</source>
        <translation>1 扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="69" />
        <source>2 Locate</source>
        <translation>2 定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="70" />
        <source>3 Review</source>
        <translation>3 核对</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="71" />
        <source>4 Sample</source>
        <translation>4 扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="72" />
        <source>5 Done</source>
        <translation>5 完成</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="82" />
        <source>Scanner</source>
        <translation>扫描仪</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="85" />
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="89" />
        <source>State:</source>
        <translation>状态：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="93" />
        <source>Progress:</source>
        <translation>进度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="100" />
        <source>Motor angle:</source>
        <translation>电机角度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="98" />
        <source>Points:</source>
        <translation>点数：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="103" />
        <source>Next action</source>
        <translation>下一步操作</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="108" />
        <source>registration or ticket number</source>
        <translation>车牌号或过磅票号</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="115" />
        <source>Truck id:</source>
        <translation>车牌号/票号：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="121" />
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="122" />
        <source>Locate</source>
        <translation>定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="123" />
        <source>Send to arm</source>
        <translation>发送到机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="124" />
        <source>Next truck</source>
        <translation>下一辆车</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="125" />
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="134" />
        <source>Waiting for a truck.</source>
        <translation>等待车辆。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="139" />
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="151" />
        <source>Length:</source>
        <translation>长度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="152" />
        <source>Width:</source>
        <translation>宽度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="153" />
        <source>Quality:</source>
        <translation>质量：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="155" />
        <source>Corner</source>
        <translation>角点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="157" />
        <source>Corner coordinates</source>
        <translation>角点坐标</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="168" />
        <source>Sampling</source>
        <translation>扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="173" />
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="389" />
        <source>%v of %m points</source>
        <translation>%v / %m 个点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="176" />
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="176" />
        <source>Surface (m)</source>
        <translation>粮面 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="177" />
        <source>Limit (m)</source>
        <translation>深度极限 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="186" />
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="187" />
        <source>Where the probe goes in (metres, the arm's frame when it is calibrated)</source>
        <translation>探头插入的位置（米；已标定时为机械臂坐标系）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="188" />
        <source>Height of the grain surface under the point (m)</source>
        <translation>该点下方粮面的高度 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="189" />
        <source>Depth limit: the lowest height the probe may reach (m)</source>
        <translation>深度极限：探头可到达的最低高度 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="220" />
        <source>The truck id is %d characters long; at most %d are allowed.</source>
        <translation>车牌号/票号长 %d 个字符；最多允许 %d 个。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="225" />
        <source>The truck id may not hold %s: only letters, digits, spaces and - _ . / · (correct it or clear it).</source>
        <translation>车牌号/票号不能包含 %s：只能包含字母、数字、空格和 - _ . / · （请改正或清空）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="245" />
        <source>Type the truck's registration or the ticket number again: letters, digits, spaces and - _ . / · only, at most %d characters; or clear the field to go on without it.</source>
        <translation>请重新输入车牌号或票号：只能用字母、数字、空格和 - _ . / ·，最多 %d 个字符；或清空此栏不填继续。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="317" />
        <source>No result yet</source>
        <translation>暂无结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="325" />
        <source>PASS — ready to sample</source>
        <translation>通过 — 可以扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="330" />
        <source>REFUSED: %s</source>
        <translation>拒绝：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="345" />
        <source>%s m (refused)</source>
        <translation>%s m（已拒绝）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="354" />
        <source>NOT FULLY SAMPLED: the arm link was lost after %d of %d points</source>
        <translation>未完成扦样：机械臂连接在 %d / %d 个点后中断</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="392" />
        <source>plan cut after %v of %m points</source>
        <translation>计划在 %v / %m 个点后中断</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="395" />
        <source>sampled</source>
        <translation>已扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="397" />
        <source>not sampled (link lost)</source>
        <translation>未扦样（连接中断）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="399" />
        <source>moving</source>
        <translation>移动中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="399" />
        <source>sampling</source>
        <translation>扦样中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="401" />
        <source>waiting</source>
        <translation>等待</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="407" />
        <source>point %d: x %.3f, y %.3f, z %.3f m (the ground plane under it)</source>
        <translation>第 %d 点：x %.3f，y %.3f，z %.3f m（其下方的地平面）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="429" />
        <source>PREVIEW, not sent to the arm: %s</source>
        <translation>预览，不会发送给机械臂：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="432" />
        <source>PREVIEW of the settings being edited: not sent to the arm</source>
        <translation>正在编辑的设置的预览：不会发送给机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="445" />
        <source>preview</source>
        <translation>预览</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="54" />
        <source>ROI points %s</source>
        <translation>ROI 点数 %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="58" />
        <source>side</source>
        <translation>侧板</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="59" />
        <source>rear</source>
        <translation>后板</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="65" />
        <source>%s line RMS %.0f mm</source>
        <translation>%s 直线均方根 %.0f mm</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="71" />
        <source>corner angle %.1f°</source>
        <translation>角点夹角 %.1f°</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/result_figures.py" line="77" />
        <source>ground tilt %.2f°</source>
        <translation>地面倾角 %.2f°</translation>
    </message>
</context>
<context>
    <name>PastRuns</name>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="42" />
        <source>Finish the current truck first (send it, or press Next truck).</source>
        <translation>请先完成当前车辆（发送给机械臂，或按“下一辆车”）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="75" />
        <source>Run %d: PASS, %s</source>
        <translation>第 %d 次作业：合格，%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="75" />
        <source>Run %d: REFUSED, %s</source>
        <translation>第 %d 次作业：拒绝，%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="83" />
        <source>Run %d of %s (%s) shown; Locate runs it again.</source>
        <translation>已显示第 %d 次作业（%s，%s）；按“定位”可重新定位。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="89" />
        <source>Run %d of %s (%s) shown without its scan (pruned).</source>
        <translation>已显示第 %d 次作业（%s，%s），其扫描文件已按保留期删除。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="98" />
        <source>sent</source>
        <translation>已发送</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="99" />
        <source>refused</source>
        <translation>已拒绝</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="100" />
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="101" />
        <source>located</source>
        <translation>已定位（未发送）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="102" />
        <source>failed</source>
        <translation>未定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="119" />
        <source>Select a run in the history first.</source>
        <translation>请先在历史记录中选择一次作业。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="122" />
        <source>Save the run's report</source>
        <translation>保存作业报告</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="152" />
        <source>Report saved to %s</source>
        <translation>报告已保存到 %s</translation>
    </message>
</context>
<context>
    <name>PickPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="58" />
        <source>Start picking</source>
        <translation>开始选点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="65" />
        <source>Undo last</source>
        <translation>撤销上一点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="66" />
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="67" />
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="150" />
        <source>click %n more point(s) in the view</source>
        <translation><numerusform>请在视图中再点击 %n 个点</numerusform></translation>
    </message>
</context>
<context>
    <name>RecordsUi</name>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="84" />
        <location filename="../../truckloc_gui/records_view/ui.py" line="141" />
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="107" />
        <source>Report (PDF)...</source>
        <translation>报告 (PDF)…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="108" />
        <source>Verify with this run...</source>
        <translation>用此记录校验…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="125" />
        <source>Verification</source>
        <translation>校验</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="143" />
        <source>Report of the selected run (PDF)...</source>
        <translation>所选记录的报告 (PDF)…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="145" />
        <location filename="../../truckloc_gui/records_view/ui.py" line="167" />
        <source>Verify against a reference truck...</source>
        <translation>用参考车辆校验…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="148" />
        <source>Operator name...</source>
        <translation>操作员姓名…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="150" />
        <source>&amp;Records</source>
        <translation>记录(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="166" />
        <source>Sign in as another technician...</source>
        <translation>以其他技术员身份登录…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="170" />
        <source>Site saves and verifications are recorded with the signed-in technician's name. Leaving technician mode signs out.</source>
        <translation>保存场地文件和校验时会记录已登录技术员的姓名。退出技术员模式即注销。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="178" />
        <source>Records</source>
        <translation>记录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="224" />
        <source>History unavailable: %s</source>
        <translation>历史记录不可用：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="283" />
        <source>Run %d recorded in the history.</source>
        <translation>第 %d 次作业已记入历史。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="302" />
        <source>Signed in: %s</source>
        <translation>已登录：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="304" />
        <source>Not signed in: saving the site asks for your name and PIN.</source>
        <translation>未登录：保存场地文件时会要求输入姓名和 PIN。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="315" />
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="316" />
        <source>Name recorded with each run:</source>
        <translation>每次作业记录的姓名：</translation>
    </message>
</context>
<context>
    <name>RefusalAdvice</name>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="27" />
        <source>Refused: %s The load, not the parking, is the cause: sample this truck by hand.</source>
        <translation>拒绝：%s 原因在于装载情况而非停车位置：请人工扦样。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="32" />
        <source>Refused: %s Clear what lies on the load (tarp, bows, ladder) or sample by hand.</source>
        <translation>拒绝：%s 请清除货物上的物体（篷布、篷杆、梯子）或人工扦样。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="37" />
        <source>Refused: %s Nothing to sample: let the truck go, or sample by hand.</source>
        <translation>拒绝：%s 无需扦样：请放行车辆，或人工扦样。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="41" />
        <source>Refused: %s Make sure no one is on the load, then scan again.</source>
        <translation>拒绝：%s 请确认货物上无人，然后再次扫描。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/refusal_advice.py" line="45" />
        <source>Refused: %s A technician must set the floor height in the site file.</source>
        <translation>拒绝：%s 需由技术员在场地文件中设置车厢底板高度。</translation>
    </message>
</context>
<context>
    <name>SamplingForm</name>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="52" />
        <source>Sampling</source>
        <translation>扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="61" />
        <source>random each truck</source>
        <translation>每辆车随机</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="66" />
        <source>e.g. 8: 5; 14: 7</source>
        <translation>例如 8: 5; 14: 7</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="71" />
        <source>e.g. 0.25 0.5; 0.75 0.5</source>
        <translation>例如 0.25 0.5; 0.75 0.5</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="76" />
        <source>Margin from the walls (m):</source>
        <translation>距厢壁边距 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="77" />
        <source>Number of points:</source>
        <translation>扦样点数：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="78" />
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="79" />
        <source>Pattern:</source>
        <translation>布点方式：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="80" />
        <source>Count by length:</source>
        <translation>按长度定点数：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="81" />
        <source>Grid rows x columns:</source>
        <translation>网格行 x 列：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="82" />
        <source>Custom positions (fractions):</source>
        <translation>自定义位置（比例）：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="83" />
        <source>Probe radius (m):</source>
        <translation>扦样器半径 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="84" />
        <source>Clearance from obstacles (m):</source>
        <translation>与障碍物的间距 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="86" />
        <source>Clearance above the floor (m):</source>
        <translation>距车厢底板的余量 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="98" />
        <source>[[sampling.count_by_length]] rows: up_to metres and its count, in order</source>
        <translation>[[sampling.count_by_length]] 各行：长度上限 up_to（米）及其点数，按长度递增</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="102" />
        <source>Fractions 0..1 of the length (from the rear) and the width (from the scanned side)</source>
        <translation>长度（从后板起）和宽度（从扫描侧起）的比例，取 0..1</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="212" />
        <source>%s (Not used by this pattern: it is not saved.)</source>
        <translation>%s（此模式不使用该项：不会保存。）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="219" />
        <source>The seed must be a whole number or empty.</source>
        <translation>随机种子必须是整数或留空。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="180" />
        <source>A grid takes at most 32 points (rows x columns).</source>
        <translation>网格最多 32 个点（行 x 列）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="190" />
        <source>The probe radius must be less than the margin.</source>
        <translation>扦样器半径必须小于边距。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="228" />
        <source>A custom pattern needs positions: length and width fractions, e.g. 0.5 0.5.</source>
        <translation>自定义布点需要位置：长度和宽度的比例，例如 0.5 0.5。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="232" />
        <source>At most 32 custom positions.</source>
        <translation>自定义位置最多 32 个。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="240" />
        <source>Position %d must be two numbers (length width), got '%s'.</source>
        <translation>位置 %d 必须是两个数（长度 宽度），现为“%s”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="246" />
        <source>Position %d: fractions must lie within 0..1, got %s %s.</source>
        <translation>位置 %d：比例必须在 0..1 之间，现为 %s %s。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="263" />
        <source>Row %d must read 'up to metres: count', got '%s'.</source>
        <translation>第 %d 行应写成“长度上限米数: 点数”，现为“%s”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="269" />
        <source>Row %d: the length must be above 0 and the count 1 to 32.</source>
        <translation>第 %d 行：长度必须大于 0，点数为 1 到 32。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/sampling_form.py" line="274" />
        <source>Row %d: the lengths must go up (%s m follows %s m).</source>
        <translation>第 %d 行：长度必须递增（%s m 排在 %s m 之后）。</translation>
    </message>
</context>
<context>
    <name>SettingsTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="61" />
        <source>Layout</source>
        <translation>布局</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="64" />
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="68" />
        <source>automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="65" />
        <source>left</source>
        <translation>左侧</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="66" />
        <source>right</source>
        <translation>右侧</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="69" />
        <source>near</source>
        <translation>近端</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="70" />
        <source>far</source>
        <translation>远端</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="71" />
        <source>Side facing the scanner:</source>
        <translation>朝向扫描仪的一侧：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="72" />
        <source>Rear panel:</source>
        <translation>后板位置：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="74" />
        <source>ROI minimum height (m):</source>
        <translation>ROI 最低高度 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="109" />
        <source>Cancel changes</source>
        <translation>取消更改</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="89" />
        <source>Method parameters</source>
        <translation>算法参数</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="95" />
        <source>Serial ports (station file)</source>
        <translation>串口（站点文件）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="99" />
        <source>Refresh the list of ports</source>
        <translation>刷新端口列表</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="100" />
        <source>Sampling arm:</source>
        <translation>扦样机械臂：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="101" />
        <source>Scanner motor:</source>
        <translation>扫描仪电机：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="103" />
        <source>Apply ports and reconnect</source>
        <translation>应用端口并重新连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="108" />
        <source>Apply settings</source>
        <translation>应用设置</translation>
    </message>
</context>
<context>
    <name>StationCheckTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="45" />
        <source>Checks each device of the station on its own, then a test scan: the LiDAR, the motor drive (it turns), one scan, and the arm controller (no plan is sent). The window's devices are let go for the check; connect them again afterwards.</source>
        <translation>逐一检查本站的每台设备，然后做一次试扫描：激光雷达、电机驱动器（会转动）、一次扫描，以及机械臂控制器（不发送作业计划）。检查期间窗口会释放这些设备，检查后请重新连接。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="52" />
        <source>Include a test scan (one motor revolution)</source>
        <translation>包含一次试扫描（电机转一圈）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="56" />
        <source>Run check</source>
        <translation>开始检查</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="57" />
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="58" />
        <source>Save report…</source>
        <translation>保存报告…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="65" />
        <source>Not run yet.</source>
        <translation>尚未运行。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="89" />
        <source>No station file is loaded: load one first.</source>
        <translation>未加载站点文件：请先加载。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="95" />
        <source>A scan or a plan is running: wait until it ends.</source>
        <translation>正在扫描或执行作业计划：请等待结束。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="101" />
        <source>Checking…</source>
        <translation>正在检查…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="142" />
        <source>%d step(s) FAILED. First: %s %s — %s</source>
        <translation>%d 个步骤失败。第一个：%s %s — %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="146" />
        <source>All steps passed.</source>
        <translation>所有步骤均通过。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="154" />
        <source>The check stopped: %s</source>
        <translation>检查已停止：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="176" />
        <source>Saved in %s</source>
        <translation>已保存到 %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="181" />
        <source>Save the station check report</source>
        <translation>保存站点检查报告</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/station_check.py" line="186" />
        <source>Could not save the report: %s</source>
        <translation>无法保存报告：%s</translation>
    </message>
</context>
<context>
    <name>TechnicianPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="43" />
        <source>Click the four corners of the parking rectangle in order around it. Drag a numbered corner to move it; Cancel keeps the old ROI.</source>
        <translation>按顺序点击停车矩形的四个角点。拖动带编号的角点可移动它；“取消”保留原 ROI。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="55" />
        <source>Ground</source>
        <translation>地面</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="56" />
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="57" />
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="58" />
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="59" />
        <source>Files</source>
        <translation>文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="60" />
        <source>Station check</source>
        <translation>站点检查</translation>
    </message>
</context>
<context>
    <name>TechnicianRecords</name>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="47" />
        <source>Sign in as a technician first (Records tab of technician mode).</source>
        <translation>请先以技术员身份登录（技术员模式的“记录”页）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="65" />
        <source>Sign in as a technician first.</source>
        <translation>请先以技术员身份登录。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="73" />
        <source>PIN of %s changed.</source>
        <translation>%s 的 PIN 已更改。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="86" />
        <location filename="../../truckloc_gui/records_view/technician.py" line="121" />
        <source>The site was not saved: no history to audit it.</source>
        <translation>场地文件未保存：没有可写入审计记录的历史库。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="92" />
        <location filename="../../truckloc_gui/records_view/technician.py" line="127" />
        <source>Site not saved: a technician must sign in with a name and PIN.</source>
        <translation>场地文件未保存：技术员须用姓名和 PIN 登录。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="104" />
        <source>Site saved to %s by %s; %d change(s) audited (previous kept as .bak)</source>
        <translation>场地文件已保存到 %s（技术员 %s）；已审计 %d 项更改（旧文件保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="172" />
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="172" />
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="174" />
        <source>Verification recorded: %s, deviation %.1f cm.</source>
        <translation>校验已记录：%s，偏差 %.1f cm。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="202" />
        <source>Technician mode now opens with your own name and PIN from the history; the window's old PIN no longer works.</source>
        <translation>技术员模式现在使用您在历史记录中的姓名和 PIN 进入；窗口原来的 PIN 已失效。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="210" />
        <source>Technician mode now opens with a technician account of the history; the old window PIN (1234) no longer works. Create the first account here.</source>
        <translation>技术员模式现在使用历史记录中的技术员账户进入；窗口原来的 PIN（1234）已失效。请在此创建第一个账户。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="219" />
        <source>The window's technician PIN is now the PIN of the account '%s': sign in with that name and your old PIN, then give each technician an account of their own.</source>
        <translation>窗口原来的技术员 PIN 现在是账户“%s”的 PIN：请用该名称和原来的 PIN 登录，然后为每位技术员建立各自的账户。</translation>
    </message>
</context>
<context>
    <name>TechnicianSignInDialog</name>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="35" />
        <source>Technician sign-in</source>
        <translation>技术员登录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="49" />
        <source>No technician yet: create the first one.</source>
        <translation>尚无技术员：请创建第一位。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="50" />
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="51" />
        <source>PIN</source>
        <translation>PIN</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="53" />
        <source>PIN again</source>
        <translation>再次输入 PIN</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="69" />
        <source>The two PINs differ.</source>
        <translation>两次输入的 PIN 不一致。</translation>
    </message>
</context>
<context>
    <name>VerificationBanner</name>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="57" />
        <source>The station has never been verified against a reference truck.</source>
        <translation>本站从未用参考车辆校验过。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="59" />
        <source>Verification due since </source>
        <translation>校验已于 </translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="61" />
        <source>: measure a reference truck in technician mode.</source>
        <translation> 到期：请在技术员模式下测量参考车辆。</translation>
    </message>
</context>
<context>
    <name>VerificationDialog</name>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="85" />
        <source>Verify against a reference truck</source>
        <translation>用参考车辆校验</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="90" />
        <source>plate or fleet number</source>
        <translation>车牌号或车队编号</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="102" />
        <source>Recorded run</source>
        <translation>已记录的作业</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="103" />
        <source>Scan file</source>
        <translation>扫描文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="109" />
        <source>Measure</source>
        <translation>测量</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="114" />
        <source>Record verification</source>
        <translation>记录校验</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="118" />
        <source>Technician</source>
        <translation>技术员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="119" />
        <source>Reference truck</source>
        <translation>参考车辆</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="120" />
        <source>Tape length</source>
        <translation>卷尺长度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="121" />
        <source>Tape width</source>
        <translation>卷尺宽度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="122" />
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="125" />
        <source>Site file</source>
        <translation>场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="127" />
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="132" />
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="152" />
        <source>that run did not localize the truck</source>
        <translation>该次作业未能定位车辆</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="173" />
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/verification.py" line="173" />
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
</context>
<context>
    <name>WindowArm</name>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="73" />
        <source>Arm link lost after %d of %d points, for %d s; waiting up to %d s for it. The machine may still be running: keep clear.</source>
        <translation>已扦样 %d / %d 个点后机械臂连接中断，已 %d 秒；最多等待 %d 秒。设备可能仍在运行：请远离。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="93" />
        <source>Sampling stopped: the arm link failed.</source>
        <translation>扦样停止：机械臂通信失败。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="90" />
        <location filename="../../truckloc_gui/window_arm.py" line="94" />
        <location filename="../../truckloc_gui/window_arm.py" line="110" />
        <source>Sampling arm</source>
        <translation>扦样机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="40" />
        <source>The station requires depth limits, but this arm controller does not take them: Send will be refused. A technician loads the controller program with depth limits, or sets [arm] depth_block = "auto" in the station file.</source>
        <translation>本站要求发送深度极限，但这台机械臂控制器不接收深度极限：“发送到机械臂”将被拒绝。须由技术员为控制器装入带深度极限的程序，或在站点文件中设置 [arm] depth_block = "auto"。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="45" />
        <source>This arm controller is an older program without depth limits: how deep the probe goes is left to the controller's own logic. Have a technician load the controller program with depth limits.</source>
        <translation>这台机械臂控制器是不带深度极限的旧程序：扦样杆下探多深由控制器自身的逻辑决定。请技术员为控制器装入带深度极限的程序。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="51" />
        <source> (no depth limits)</source>
        <translation>（无深度极限）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="63" />
        <source>Review the result, then press Send to arm.</source>
        <translation>请核对结果，然后点“发送到机械臂”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="85" />
        <source>Nothing was sent: this arm controller takes no depth limits and the station requires them. A technician changes the controller program or the station file (see the message).</source>
        <translation>未发送任何内容：这台机械臂控制器不接收深度极限，而本站要求发送。须由技术员更换控制器程序或修改站点文件（见提示框）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="104" />
        <source>Plan cut after %d of %d points: the arm link was lost. Check the machine (it may still be running the plan), then press Connect.</source>
        <translation>计划在 %d / %d 个点后中断：机械臂连接丢失。请检查设备（它可能仍在执行该计划），然后点“连接”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_arm.py" line="127" />
        <source>Arm connected again. %d of the plan's points were sampled: press Locate to send the plan again, or Next truck.</source>
        <translation>机械臂已重新连接。该计划已扦样 %d 个点：点“定位”可再次发送计划，或点“下一辆车”。</translation>
    </message>
</context>
<context>
    <name>WindowFiles</name>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="26" />
        <source>Open a recorded scan</source>
        <translation>打开已记录的扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="35" />
        <source>Opening %s...</source>
        <translation>正在打开 %s…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="48" />
        <source>%s was not opened. Open another scan, or press Scan.</source>
        <translation>%s 未能打开。请打开另一个扫描文件，或按“扫描”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="50" />
        <source>%s was not opened; the scan shown before is still here.</source>
        <translation>%s 未能打开；之前显示的扫描仍在。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="64" />
        <source>Opened %s (%s points). Press Locate.</source>
        <translation>已打开 %s（%s 个点）。请点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="77" />
        <source>Save the scan</source>
        <translation>保存扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="88" />
        <source>Scan saved to %s</source>
        <translation>扫描已保存到 %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="96" />
        <source>Load a site file</source>
        <translation>加载场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="120" />
        <source>A technician loads one: Technician mode → Files → Load site file...</source>
        <translation>须由技术员加载：技术员模式 → 文件 → 加载场地文件…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="122" />
        <source>No usable site file (%s). %s</source>
        <translation>没有可用的场地文件（%s）。%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="123" />
        <source>No site file is loaded. %s</source>
        <translation>未加载场地文件。%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="128" />
        <source>Save the site file</source>
        <translation>保存场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="149" />
        <source>Site saved to %s (previous kept as .bak)</source>
        <translation>场地文件已保存到 %s（上一版保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="155" />
        <source>Load a station file</source>
        <translation>加载站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="173" />
        <source>Save the station file</source>
        <translation>保存站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_files.py" line="187" />
        <source>Station saved to %s (previous kept as .bak)</source>
        <translation>站点文件已保存到 %s（上一版保留为 .bak）</translation>
    </message>
</context>
<context>
    <name>WindowFrame</name>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="46" />
        <source>Open scan...</source>
        <translation>打开扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="47" />
        <source>Save scan...</source>
        <translation>保存扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="48" />
        <source>Top view</source>
        <translation>俯视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="49" />
        <source>Perspective</source>
        <translation>透视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="50" />
        <source>Fit view</source>
        <translation>适应视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="51" />
        <source>Technician mode</source>
        <translation>技术员模式</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="55" />
        <source>Colour by height</source>
        <translation>按高度着色</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="58" />
        <source>Colour by intensity</source>
        <translation>按强度着色</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="65" />
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="82" />
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="86" />
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="87" />
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="96" />
        <source>&amp;Technician</source>
        <translation>技术员(&amp;T)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="98" />
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="118" />
        <location filename="../../truckloc_gui/window_frame.py" line="146" />
        <source>Scanner</source>
        <translation>扫描仪</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="119" />
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="120" />
        <source>no site file</source>
        <translation>无场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="149" />
        <source>Sampling arm</source>
        <translation>扦样机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="162" />
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="163" />
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="164" />
        <source>busy</source>
        <translation>工作中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_frame.py" line="165" />
        <source>fault</source>
        <translation>故障</translation>
    </message>
</context>
<context>
    <name>WindowPreview</name>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="46" />
        <source>Locate a truck to preview these settings on it before you apply them.</source>
        <translation>请先定位一辆车，在应用这些设置前在其上预览。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="54" />
        <source>No preview: correct the setting marked in red.</source>
        <translation>无预览：请更正红字标出的设置。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="57" />
        <source>a sampling setting is not valid (technician mode).</source>
        <translation>有一项扦样设置无效（技术员模式）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="64" />
        <source>Planning the preview on the last truck...</source>
        <translation>正在最近一辆车上计算预览……</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="79" />
        <source>A preview of new sampling settings is shown on this refused truck; it cannot be sent to the arm whatever the settings. Apply or Cancel them in technician mode.</source>
        <translation>正在显示新扦样设置在这辆被拒绝车辆上的预览；无论如何设置，这辆车都不能发送到机械臂。请在技术员模式中应用或取消这些设置。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="83" />
        <source>A preview of new sampling settings is shown: Apply or Cancel them in technician mode to see this truck's plan and send it.</source>
        <translation>当前显示的是新扦样设置的预览：请在技术员模式中应用或取消这些设置，才能看到并发送这辆车的扦样方案。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="98" />
        <source>Preview: these settings give no plan: %s</source>
        <translation>预览：这些设置得不到扦样方案：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="103" />
        <source>Preview: %d point(s) on the last truck. Apply keeps these settings.</source>
        <translation>预览：最近一辆车上 %d 个点。点“应用”即保留这些设置。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="111" />
        <source>No preview: %s</source>
        <translation>无预览：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="154" />
        <source>Sampling settings written to %s. Locate again to plan this truck with them.</source>
        <translation>扦样设置已写入 %s。请重新定位，用新设置为这辆车布点。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="156" />
        <source>Sampling settings written to %s.</source>
        <translation>扦样设置已写入 %s。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="160" />
        <source>site: %s</source>
        <translation>场地：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/window_preview.py" line="134" />
        <source>site: %s (changed, not saved)</source>
        <translation>场地：%s（已修改，未保存）</translation>
    </message>
</context>
<context>
    <name>WindowVerificationDialog</name>
    <message>
        <location filename="../../truckloc_gui/records_view/verify.py" line="30" />
        <source>from the truck located in the window</source>
        <translation>取自窗口中刚定位的车辆</translation>
    </message>
</context>
<context><name>MethodParameters</name><message><source>Highest point kept above the ground (m):</source><translation>保留的最高点（高于地面） (m)：</translation></message><message><source>Points a 5 cm cell needs for the reference lines:</source><translation>5 cm 栅格参与参考线所需点数：</translation></message><message><source>Half-width of the band around a reference line (m):</source><translation>参考线两侧带的半宽 (m)：</translation></message><message><source>RANSAC line tries:</source><translation>RANSAC 直线尝试次数：</translation></message><message><source>RANSAC random seed:</source><translation>RANSAC 随机种子：</translation></message><message><source>RANSAC inlier distance to a line (m):</source><translation>RANSAC 内点到直线的距离 (m)：</translation></message><message><source>Points drawn per RANSAC try:</source><translation>每次 RANSAC 尝试抽取的点数：</translation></message><message><source>Distance to the face that fixes a panel's end (m):</source><translation>确定车板端点的端面距离 (m)：</translation></message><message><source>Panel height above which its ends are read (0..1):</source><translation>读取端点的车板高度比例以上 (0..1)：</translation></message><message><source>Depth inside a far end where its estimate starts (m):</source><translation>远端内侧估计起点的深度 (m)：</translation></message><message><source>Panel length before the end whose density the estimate uses (m):</source><translation>估计所用端点前的车板长度 (m)：</translation></message><message><source>Depth behind the outer face where end-face points are read (m):</source><translation>读取端面点的外侧面后方深度 (m)：</translation></message><message><source>Window either side of the end for its end face (m):</source><translation>端点两侧寻找端面的窗口 (m)：</translation></message><message><source>End-face points needed to place an end:</source><translation>定位端点所需端面点数：</translation></message><message><source>Length at each panel end used to refit its line (m):</source><translation>车板两端用于重新拟合直线的长度 (m)：</translation></message><message><source>Density walk cell length (m):</source><translation>密度行走栅格长度 (m)：</translation></message><message><source>Density drop that ends the walk (0..1):</source><translation>结束密度行走的密度下降比 (0..1)：</translation></message><message><source>Cells after it that must all show the drop:</source><translation>之后须都出现下降的栅格数：</translation></message><message><source>Band each side of the panel line for the density walk (m):</source><translation>密度行走时车板直线两侧的带宽 (m)：</translation></message><message><source>Lasting change of the panel top that ends it (a cab) (m):</source><translation>使车板结束的持续顶高变化（驾驶室） (m)：</translation></message><message><source>Top-edge offset that marks another body flush with the side (m):</source><translation>表明另一车体与侧板齐平的顶边偏移 (m)：</translation></message><message><source>Length the top edge must stay offset before the end (m):</source><translation>顶边在端点前须保持偏移的长度 (m)：</translation></message><message><source>Shortest hole in a panel that ends it (m):</source><translation>使车板结束的最短空洞 (m)：</translation></message><message><source>Points a hole must miss to count:</source><translation>空洞须缺失的点数：</translation></message><message><source>Density that makes a hole, of the panel's own (0..1):</source><translation>构成空洞的密度（相对车板自身） (0..1)：</translation></message><message><source>Rays a gap must let through, of those the panel would catch (0..1):</source><translation>间隙须透过的射线比例（相对车板应挡住的） (0..1)：</translation></message><message><source>Margin inside the panels where the inside is read (m):</source><translation>读取车厢内部时离车板的边距 (m)：</translation></message><message><source>Inside height step (retired) (m):</source><translation>内部高度台阶（已停用） (m)：</translation></message><message><source>Inside points needed (retired):</source><translation>内部所需点数（已停用）：</translation></message><message><source>Inside distance after the end (retired) (m):</source><translation>端点后的内部距离（已停用） (m)：</translation></message><message><source>Inside distance before the end (retired) (m):</source><translation>端点前的内部距离（已停用） (m)：</translation></message><message><source>Inside distance after a gap (retired) (m):</source><translation>间隙后的内部距离（已停用） (m)：</translation></message><message><source>Depth under the panel top where the far inner face is read (m):</source><translation>读取远侧内侧面的车板顶下深度 (m)：</translation></message><message><source>Window before the far end where the front panel's face is sought (m):</source><translation>远端前寻找前板内侧面的窗口 (m)：</translation></message><message><source>Largest gap between the front face and the walk's end (m):</source><translation>前板内侧面与行走端点的最大差距 (m)：</translation></message><message><source>Depth under the panel top where a wall's ray band ends (m):</source><translation>车板顶下射线带结束的深度 (m)：</translation></message><message><source>Distance in from a wall's corners where its rays count (m):</source><translation>从墙角向内计数射线的距离 (m)：</translation></message><message><source>Depth behind a wall for a ray to have passed through it (m):</source><translation>判定射线穿墙所需的墙后深度 (m)：</translation></message><message><source>Wall length over which rays through are counted (m):</source><translation>统计穿墙射线的墙长 (m)：</translation></message><message><source>Rays through a window before its share counts:</source><translation>窗口比例生效前所需穿过射线数：</translation></message><message><source>Largest share of rays through a wall (0..1):</source><translation>穿墙射线的最大比例 (0..1)：</translation></message><message><source>Sparsest scan accepted (returns per square degree):</source><translation>可接受的最稀疏扫描（每平方度回波数）：</translation></message><message><source>Largest panel line RMS (m):</source><translation>车板直线的最大均方根 (m)：</translation></message><message><source>Fewest points on a panel line:</source><translation>车板直线的最少点数：</translation></message><message><source>Smallest share of panel points on its line (0..1):</source><translation>车板点落在直线上的最小比例 (0..1)：</translation></message><message><source>Smallest visible share of a panel's length (0..1):</source><translation>车板长度可见的最小比例 (0..1)：</translation></message><message><source>Points a coverage bin holds on average:</source><translation>覆盖分格的平均点数：</translation></message><message><source>Longest coverage bin (m):</source><translation>覆盖分格的最大长度 (m)：</translation></message><message><source>Largest corner angle error from 90° (°):</source><translation>角点夹角偏离 90° 的最大误差 (°)：</translation></message><message><source>Distance from the side line for a rear fit along the side (m):</source><translation>沿侧板拟合后板时离侧板直线的距离 (m)：</translation></message><message><source>Depth under the side top where the rear is sought again (m):</source><translation>再次寻找后板时侧板顶下的深度 (m)：</translation></message><message><source>Side face density that marks its upper edge (0..1):</source><translation>标出侧面上沿的侧面密度比例 (0..1)：</translation></message><message><source>Largest panel bulge (m):</source><translation>车板最大鼓出 (m)：</translation></message><message><source>Largest gap between the two panel-thickness estimates (m):</source><translation>两种板厚估计的最大差距 (m)：</translation></message><message><source>Scanner's full beam divergence (mrad):</source><translation>扫描仪光束全发散角（毫弧度）：</translation></message><message><source>Thinnest panel accepted (m):</source><translation>可接受的最薄车板 (m)：</translation></message><message><source>Thickest panel accepted (m):</source><translation>可接受的最厚车板 (m)：</translation></message><message><source>Side length nearest the scanner where the top rim is read (m):</source><translation>读取顶沿的近扫描仪侧板长度 (m)：</translation></message><message><source>Layer either side of the rim's height (m):</source><translation>顶沿高度两侧的层厚 (m)：</translation></message><message><source>Rim points needed to measure the thickness:</source><translation>测量板厚所需顶沿点数：</translation></message><message><source>Passes that re-read the rim's height:</source><translation>重新读取顶沿高度的遍数：</translation></message><message><source>Largest change between the last two rim passes (m):</source><translation>最后两遍顶沿的最大变化 (m)：</translation></message><message><source>Largest share of panel points going on past an end (0..1):</source><translation>端点后仍延续的车板点最大比例 (0..1)：</translation></message><message><source>Points past the end before that share counts:</source><translation>该比例生效前端点后所需点数：</translation></message><message><source>Window past and before the end for that count (m):</source><translation>端点前后计数的窗口 (m)：</translation></message><message><source>Band either side of the panel line for that count (m):</source><translation>计数时车板直线两侧的带宽 (m)：</translation></message><message><source>Depth below the panel top counted as its upper part (m):</source><translation>车板顶下算作上部的深度 (m)：</translation></message><message><source>Distance from the rear and far end free of cross walls (m):</source><translation>后板和远端不得有横墙的距离 (m)：</translation></message><message><source>Band about the panel top where a cross wall's edge is read (m):</source><translation>读取横墙顶边的车板顶附近带宽 (m)：</translation></message><message><source>Points a 10 cm slice needs to be a cross wall:</source><translation>10 cm 切片构成横墙所需点数：</translation></message><message><source>Cross wall density against the slices around it (times):</source><translation>横墙密度相对周围切片的倍数（倍）：</translation></message><message><source>Share of the inside's width a cross wall must cross (0..1):</source><translation>横墙须横跨的内部宽度比例 (0..1)：</translation></message><message><source>Window either side of a wall where its straightness is read (m):</source><translation>读取墙体平直度的两侧窗口 (m)：</translation></message><message><source>Distance from the wall for a strip to be on it (m):</source><translation>条带算作在墙上的距离 (m)：</translation></message><message><source>Share of strips a wall must cross straight (0..1):</source><translation>墙体须平直横穿的条带比例 (0..1)：</translation></message><message><source>Distance a corner may lie outside the ROI (m):</source><translation>角点可超出 ROI 的距离 (m)：</translation></message><message><source>Shortest compartment accepted (m):</source><translation>可接受的最短车厢 (m)：</translation></message><message><source>Longest compartment accepted (m):</source><translation>可接受的最长车厢 (m)：</translation></message><message><source>Narrowest compartment accepted (m):</source><translation>可接受的最窄车厢 (m)：</translation></message><message><source>Widest compartment accepted (m):</source><translation>可接受的最宽车厢 (m)：</translation></message><message><source>Ground patch band about the picked plane (m):</source><translation>地面点到所选平面的带宽 (m)：</translation></message><message><source>Ground patch smoothing (Gaussian sigma) (m):</source><translation>地面区域平滑（高斯标准差） (m)：</translation></message></context><context><name>Report</name><message><source>Grain truck sampling record</source><translation>粮食车辆扦样记录</translation></message><message><source>Run %d</source><translation>第 %d 次作业</translation></message><message><source>Station</source><translation>站点</translation></message><message><source>Time (UTC)</source><translation>时间 (UTC)</translation></message><message><source>Operator</source><translation>操作员</translation></message><message><source>Truck id</source><translation>车牌号/票号</translation></message><message><source>Decision</source><translation>决定</translation></message><message><source>Seed</source><translation>随机种子</translation></message><message><source>Site version</source><translation>场地文件版本</translation></message><message><source>Scan file</source><translation>扫描文件</translation></message><message><source>pruned</source><translation>已按保留期删除</translation></message><message><source>not kept</source><translation>未保留</translation></message><message><source>not given</source><translation>未填写</translation></message><message><source>PASS: the compartment was located and its points could be sampled</source><translation>合格：已定位车厢，可以在扦样点扦样</translation></message><message><source>REFUSED: %s</source><translation>拒绝：%s</translation></message><message><source>no result</source><translation>无结果</translation></message><message><source>Length</source><translation>长度</translation></message><message><source>Width</source><translation>宽度</translation></message><message><source>Top view</source><translation>俯视图</translation></message><message><source>site x (m)</source><translation>场地 x (m)</translation></message><message><source>site y (m)</source><translation>场地 y (m)</translation></message><message><source>height above ground (m)</source><translation>离地高度 (m)</translation></message><message><source>parking rectangle</source><translation>停车区</translation></message><message><source>compartment outline</source><translation>车厢轮廓</translation></message><message><source>safe zone</source><translation>安全区</translation></message><message><source>sampling points</source><translation>扦样点</translation></message><message><source>no scan file kept for this run: outline only</source><translation>此次作业未保留扫描文件：仅显示轮廓</translation></message><message><source>Sampling points</source><translation>扦样点</translation></message><message><source>x (m)</source><translation>x (m)</translation></message><message><source>y (m)</source><translation>y (m)</translation></message><message><source>surface (m)</source><translation>粮面 (m)</translation></message><message><source>depth limit (m)</source><translation>深度极限 (m)</translation></message><message><source>Arm</source><translation>机械臂</translation></message><message><source>no sampling points: the truck was not located</source><translation>无扦样点：未能定位车辆</translation></message><message><source>Station verification</source><translation>站点校验</translation></message><message><source>verified %s by %s against %s: deviation %.1f cm (limit %.1f cm); valid until %s</source><translation>%s 由 %s 用 %s 校验：偏差 %.1f cm（限值 %.1f cm）；有效期至 %s</translation></message><message><source>OVERDUE: the last passing verification (%s) expired on %s</source><translation>已过期：最近一次合格校验（%s）已于 %s 到期</translation></message><message><source>NOT VERIFIED: no passing verification before this run</source><translation>未校验：此次作业之前没有合格的校验</translation></message><message><source>not known: the report was made without the station's history</source><translation>未知：生成报告时没有站点历史记录</translation></message><message><source>Quality checks</source><translation>质量检查</translation></message><message><source>Check</source><translation>检查项</translation></message><message><source>Figure</source><translation>数值</translation></message><message><source>Limit</source><translation>限值</translation></message><message><source>Result</source><translation>结果</translation></message><message><source>ok</source><translation>通过</translation></message><message><source>did not pass</source><translation>未通过</translation></message><message><source>Quality figures</source><translation>质量数值</translation></message><message><source>Processing time %.2f s</source><translation>处理时间 %.2f 秒</translation></message><message><source>raw recording %s (truckloc replay)</source><translation>原始记录 %s（用 truckloc replay 回放）</translation></message><message><source>Inspector</source><translation>检验员</translation></message><message><source>Signature</source><translation>签名</translation></message><message><source>Page %d of %d</source><translation>第 %d 页，共 %d 页</translation></message><message><source>(continued)</source><translation>（续）</translation></message><message><source>sent</source><translation>已发送</translation></message><message><source>refused</source><translation>已拒绝</translation></message><message><source>aborted</source><translation>已中止</translation></message><message><source>failed</source><translation>未定位</translation></message><message><source>located</source><translation>已定位（未发送）</translation></message><message><source>sampled</source><translation>已扦样</translation></message><message><source>not sampled</source><translation>未扦样</translation></message><message><source>fault %d</source><translation>故障 %d</translation></message><message><source>not sent</source><translation>未发送</translation></message><message><source>scanner returns per square degree</source><translation>扫描仪每平方度回波数</translation></message><message><source>side panel: points on its line</source><translation>侧板：直线上的点数</translation></message><message><source>side panel: share of points on its line</source><translation>侧板：直线上点的比例</translation></message><message><source>side panel: line RMS (m)</source><translation>侧板：直线均方根 (m)</translation></message><message><source>side panel: walk ends at the parking edge</source><translation>侧板：追踪止于停车区边缘</translation></message><message><source>side panel: covered share of its length</source><translation>侧板：长度覆盖比例</translation></message><message><source>side panel: bulge (m)</source><translation>侧板：鼓出 (m)</translation></message><message><source>rear panel: points on its line</source><translation>后板：直线上的点数</translation></message><message><source>rear panel: share of points on its line</source><translation>后板：直线上点的比例</translation></message><message><source>rear panel: line RMS (m)</source><translation>后板：直线均方根 (m)</translation></message><message><source>rear panel: walk ends at the parking edge</source><translation>后板：追踪止于停车区边缘</translation></message><message><source>rear panel: covered share of its length</source><translation>后板：长度覆盖比例</translation></message><message><source>rear panel: bulge (m)</source><translation>后板：鼓出 (m)</translation></message><message><source>corner off a right angle (degrees)</source><translation>角点偏离直角（度）</translation></message><message><source>length (m)</source><translation>长度 (m)</translation></message><message><source>width (m)</source><translation>宽度 (m)</translation></message><message><source>corners outside the parking rectangle (m)</source><translation>角点超出停车区 (m)</translation></message><message><source>side panel: points past its end</source><translation>侧板：端部之外的点</translation></message><message><source>rear panel: points past its end</source><translation>后板：端部之外的点</translation></message><message><source>front panel against the side's end (m)</source><translation>前板与侧板端部之差 (m)</translation></message><message><source>side panel: top edge off the top up to its end (m)</source><translation>侧板：顶边偏离顶部直到端点（m）</translation></message><message><source>wall across the inside (m from the rear)</source><translation>车厢内横墙（距后板 m）</translation></message><message><source>wall facing the scanner inside (m from the rear)</source><translation>车厢内朝向扫描仪的墙（距后板 m）</translation></message><message><source>rear panel thickness (m)</source><translation>后板厚度 (m)</translation></message><message><source>rays through a located panel</source><translation>穿过已定位车板的射线</translation></message></context><context><name>Reasons</name><message><source>the ROI holds no scan points higher than min_height = {min_height} m above the ground: check [roi] corners and [ground] against this scan</source><translation>停车区域（ROI）内没有高出地面 {min_height} m 以上的扫描点：请对照此次扫描检查 [roi] 角点和 [ground] 设置</translation></message><message><source>{path}: scan file not found</source><translation>{path}：找不到扫描文件</translation></message><message><source>{path}: {detail}</source><translation>{path}：{detail}</translation></message><message><source>truncated {kind}: header says {count} points, file holds {available}</source><translation>{kind} 文件不完整：文件头写明 {count} 个点，文件中只有 {available} 个</translation></message><message><source>{path} is not a PCD file (it is empty)</source><translation>{path} 不是 PCD 文件（文件为空）</translation></message><message><source>{path} is not a PCD file (it starts with {first!r})</source><translation>{path} 不是 PCD 文件（文件开头为 {first!r}）</translation></message><message><source>{path}, line {line}: {where}: {detail}</source><translation>{path}，第 {line} 行：{where}：{detail}</translation></message><message><source>{path}: {where}: {detail}</source><translation>{path}：{where}：{detail}</translation></message><message><source>unknown key; did you mean {close!r}?</source><translation>未知的键；是否应为 {close!r}？</translation></message><message><source>unknown key (known: {known})</source><translation>未知的键（可用的键：{known}）</translation></message><message><source>must be a number, got {kind} {value!r}</source><translation>必须是数字，实际为{kind} {value!r}</translation></message><message><source>must be greater than 0, got {value}</source><translation>必须大于 0，实际为 {value}</translation></message><message><source>must be one of {choices}, got {value!r}</source><translation>必须是 {choices} 之一，实际为 {value!r}</translation></message><message><source>{device}: cannot open {port}: {detail}; check the cable and the port name ('truckloc ports' lists them)</source><translation>{device}：无法打开串口 {port}。请检查电缆和端口名称（“truckloc ports”可列出端口）。系统信息：{detail}</translation></message><message><source>{device}: cannot open {port}: {detail} (a Linux pseudo-terminal refuses even/odd parity: use parity N); check the cable and the port name ('truckloc ports' lists them)</source><translation>{device}：无法打开串口 {port}：Linux 伪终端不接受奇偶校验，请用校验位 N；并检查电缆和端口名称（“truckloc ports”可列出端口）。系统信息：{detail}</translation></message><message><source>{device}: cannot open {port} ({detail}); check the cable and the port name ('truckloc ports' lists them)</source><translation>{device}：无法打开串口 {port}。请检查电缆和端口名称（“truckloc ports”可列出端口）。系统信息：{detail}</translation></message><message><source>{device}: cannot open {port}; check the cable, the port name ('truckloc ports' lists them) and that no other program holds it</source><translation>{device}：无法打开 {port}；请检查电缆、端口名称（“truckloc ports”可列出端口），并确认没有其他程序占用该端口</translation></message><message><source>{device}: no valid answer within {timeout:g} s on {port}</source><translation>{device}：在 {port} 上 {timeout:g} 秒内没有有效应答</translation></message><message><source>{device}: refused to read registers {first}..{last} ({reply})</source><translation>{device}：拒绝读取寄存器 {first}..{last}（{reply}）</translation></message><message><source>{device}: refused to write registers from {address} ({reply})</source><translation>{device}：拒绝写入从 {address} 开始的寄存器（{reply}）</translation></message><message><source>{device}: answered {got} registers, asked for {count} (a late answer to an earlier request)</source><translation>{device}：应答了 {got} 个寄存器，请求的是 {count} 个（是对先前请求的迟到应答）</translation></message><message><source>{device}: the answer to writing {count} registers at {address} was not its echo (function {function}, address {echo_address}, count {echo_count}): a late answer to an earlier request</source><translation>{device}：写入 {address} 处 {count} 个寄存器的应答不是其回显（功能码 {function}，地址 {echo_address}，数量 {echo_count}）：是对先前请求的迟到应答</translation></message><message><source>{device}: cannot open {port}: no such port on this computer (ports here: {ports})</source><translation>{device}：无法打开 {port}：本机没有此端口（本机端口：{ports}）</translation></message><message><source>{device}: link to {port} lost ({detail})</source><translation>{device}：与 {port} 的连接中断。请检查电缆和电源。系统信息：{detail}</translation></message><message><source>{device}: {detail}</source><translation>{device}：{detail}</translation></message><message><source>{path}: site file not found</source><translation>{path}：找不到场地文件；请检查路径，或在技术员模式 → 文件中载入场地文件</translation></message><message><source>{path}: is a folder, not a site file</source><translation>{path} 是文件夹，不是场地文件；请选择其中的 .toml 场地文件</translation></message><message><source>{path}: cannot read site file ({detail})</source><translation>{path}：无法读取场地文件，请检查文件权限。系统信息：{detail}</translation></message><message><source>{path}: site file is not UTF-8 text</source><translation>{path}：场地文件不是 UTF-8 文本；请用文本编辑器以 UTF-8 编码另存</translation></message><message><source>{path}, line {line}: not valid TOML ({detail})</source><translation>{path}，第 {line} 行：不是有效的 TOML 写法，请改正此行（解析器信息：{detail}）</translation></message><message><source>{path}: not valid TOML ({detail})</source><translation>{path}：不是有效的 TOML 文件，请检查写法（解析器信息：{detail}）</translation></message><message><source>{path}: missing table [{table}]</source><translation>{path}：缺少表 [{table}]；请补上，或重新标定后保存场地文件</translation></message><message><source>{path}, line {line}: [{table}] is missing the required key {key!r}</source><translation>{path}，第 {line} 行：[{table}] 缺少必需的键 {key!r}；请补上</translation></message><message><source>{path}: [{table}] is missing the required key {key!r}</source><translation>{path}：[{table}] 缺少必需的键 {key!r}；请补上</translation></message><message><source>must be a table ([{table}])</source><translation>必须是一个表（[{table}]）</translation></message><message><source>must be a finite number</source><translation>必须是有限的数字</translation></message><message><source>must be a whole number, got {kind} {value!r}</source><translation>必须是整数，实际为{kind} {value!r}</translation></message><message><source>must be at least {minimum}, got {value}</source><translation>至少应为 {minimum}，实际为 {value}</translation></message><message><source>must not be negative, got {value}</source><translation>不能为负数，实际为 {value}</translation></message><message><source>must be between {low:g} and {high:g} (default {default:g}), got {value:g}</source><translation>必须在 {low:g} 到 {high:g} 之间（默认 {default:g}），实际为 {value:g}</translation></message><message><source>version {version} is newer than this truckloc ({supported}); update truckloc</source><translation>版本 {version} 比本 truckloc 支持的版本（{supported}）新；请升级 truckloc</translation></message><message><source>must be a list of [{coords}] points</source><translation>必须是 [{coords}] 点的列表</translation></message><message><source>each point must be {dims} numbers, got {got!r}</source><translation>每个点必须是 {dims} 个数字，实际为 {got!r}</translation></message><message><source>holds a non-finite number</source><translation>含有非有限的数字</translation></message><message><source>must hold exactly {rows} points, got {count}</source><translation>必须正好有 {rows} 个点，实际为 {count} 个</translation></message><message><source>must hold at least {min_rows} points, got {count}</source><translation>至少需要 {min_rows} 个点，实际为 {count} 个</translation></message><message><source>must be [nx, ny, nz]</source><translation>必须写成 [nx, ny, nz]</translation></message><message><source>must not be zero</source><translation>不能为零向量</translation></message><message><source>normal and offset must be given together</source><translation>normal 和 offset 必须同时给出（或重新标定地面）</translation></message><message><source>last row must be [0, 0, 0, 1]</source><translation>最后一行必须是 [0, 0, 0, 1]</translation></message><message><source>the 3x3 part must be a rotation (a rigid transform)</source><translation>左上 3x3 部分必须是旋转矩阵（刚体变换）；请重新标定机械臂</translation></message><message><source>applies only to pattern = {file_pattern!r}</source><translation>只适用于 pattern = {file_pattern!r}</translation></message><message><source>probe_radius = {probe_radius} m leaves no room inside margin = {margin} m: the probe would touch the panels</source><translation>probe_radius = {probe_radius} m 在 margin = {margin} m 之内没有余地：探杆会碰到车厢板；请加大 margin 或减小 probe_radius</translation></message><message><source>must be at most {max_points} (the arm's plan size), got {count}</source><translation>最多为 {max_points}（机械臂计划的容量），实际为 {count}</translation></message><message><source>pattern = 'grid' needs {key} = N</source><translation>pattern = 'grid' 需要 {key} = N</translation></message><message><source>rows x columns must be at most {max_points} (the arm's plan size)</source><translation>rows x columns 最多为 {max_points}（机械臂计划的容量）</translation></message><message><source>pattern = 'custom' needs positions = [[l, w], ...]</source><translation>pattern = 'custom' 需要 positions = [[l, w], ...]</translation></message><message><source>must be a list of [length, width] fractions</source><translation>必须是 [长度, 宽度] 比例的列表</translation></message><message><source>must hold at most {max_points} positions</source><translation>最多只能有 {max_points} 个位置</translation></message><message><source>each position must be two numbers, got {got!r}</source><translation>每个位置必须是两个数字，实际为 {got!r}</translation></message><message><source>fractions must lie within 0..1 of length and width, got {got!r}</source><translation>长度和宽度比例必须在 0..1 之间，实际为 {got!r}</translation></message><message><source>must be [[sampling.count_by_length]] tables</source><translation>必须写成 [[sampling.count_by_length]] 表</translation></message><message><source>applies only to random and stratified</source><translation>只适用于 random 和 stratified 模式</translation></message><message><source>is missing {key}</source><translation>缺少 {key}</translation></message><message><source>rows must go up in length: {up_to:g} m follows {before:g} m</source><translation>各行长度必须递增：{up_to:g} m 排在 {before:g} m 之后</translation></message><message><source>the [roi] corners span {area:.2f} square metres: pick the parking rectangle's corners</source><translation>[roi] 角点围成的面积只有 {area:.2f} 平方米：请在技术员模式 → ROI 中重新选取停车区域的四个角点</translation></message><message><source>[layout] side = {side!r} contradicts rear = {rear!r}: with the scanner where it stands and the rear {rear}, it faces the truck's {implied} side</source><translation>[layout] side = {side!r} 与 rear = {rear!r} 矛盾：按扫描仪所在位置且 rear 为 {rear}，它面对的是车辆的{implied}侧；请改正 side 或 rear</translation></message><message><source>the ground patch needs at least three picked points</source><translation>地面区域至少需要选取三个点；请在技术员模式中重新选取 [ground] patch</translation></message><message><source>only {count} scan points lie on the ground patch (need at least 3): re-pick [ground] patch on bare ground in this scan</source><translation>地面区域内只有 {count} 个扫描点（至少需要 3 个）：请在此次扫描的裸露地面上重新选取 [ground] patch</translation></message><message><source>{path} is a folder, not a scan file; did you mean {inside}?</source><translation>{path} 是文件夹，不是扫描文件；是否要打开 {inside}？</translation></message><message><source>{path} is a folder, not a scan file</source><translation>{path} 是文件夹，不是扫描文件；请选择其中的扫描文件</translation></message><message><source>{path}: is a folder, not a scan file</source><translation>{path} 是文件夹，不是扫描文件；请选择其中的扫描文件</translation></message><message><source>{path}: unknown scan format {suffix!r} (use .pcd .ply .las .laz .npy or .npz)</source><translation>{path}：不认识的扫描文件格式 {suffix!r}（请使用 .pcd .ply .las .laz .npy 或 .npz）</translation></message><message><source>{path}: cannot read scan file ({detail})</source><translation>{path}：无法读取扫描文件，请检查文件权限和磁盘。系统信息：{detail}</translation></message><message><source>{path}: malformed scan file ({error_type}: {detail})</source><translation>{path}：扫描文件已损坏或格式不对，请重新扫描或换一个文件（读取信息：{error_type}: {detail}）</translation></message><message><source>{path}: scan holds no finite points</source><translation>{path}：扫描文件中没有有效的点（全部为无穷大或非数值）；请重新扫描</translation></message><message><source>{path} is not a regular file (a folder, device or pipe)</source><translation>{path} 不是普通文件（而是文件夹、设备或管道）；请换一个文件名</translation></message><message><source>the scanner returned no points; check the LiDAR</source><translation>扫描仪没有返回任何点；请检查激光雷达的电源、电缆和设置</translation></message><message><source>scan points must be an (N, 3) array, got shape {shape}</source><translation>扫描点必须是 (N, 3) 数组，实际形状为 {shape}</translation></message><message><source>scan coordinates must be numbers, got {dtype}</source><translation>扫描坐标必须是数字，实际类型为 {dtype}</translation></message><message><source>field {field!r} has {got} values for {count} points</source><translation>字段 {field!r} 的数值个数为 {got}，而点数为 {count}；文件已损坏</translation></message><message><source>scan has no {missing} field (fields: {names})</source><translation>扫描文件没有 {missing} 字段（现有字段：{names}）；请导出含 x y z 的点云</translation></message><message><source>array must be N x 3 or more columns, got shape {shape}</source><translation>数组必须是 N x 3 或更多列，实际形状为 {shape}</translation></message><message><source>array must hold real numbers, got {dtype}</source><translation>数组必须是实数，实际类型为 {dtype}</translation></message><message><source>not a valid .npy array file (a NumPy array of numbers, N x 3 or more, is expected)</source><translation>不是有效的 .npy 数组文件（应为 N x 3 或更多列的 NumPy 数值数组）</translation></message><message><source>npz has no array named 'xyz' or 'points' (has: {names})</source><translation>npz 文件中没有名为 'xyz' 或 'points' 的数组（现有：{names}）</translation></message><message><source>not a PLY file (no 'ply' magic or no end_header)</source><translation>不是 PLY 文件（没有 'ply' 开头或 end_header）</translation></message><message><source>truncated PLY header</source><translation>PLY 文件头不完整；文件可能没有写完，请重新导出</translation></message><message><source>PLY property line not understood: {text!r}</source><translation>无法识别的 PLY 属性行：{text!r}</translation></message><message><source>PLY format {fmt!r} is not ascii or binary</source><translation>PLY 格式 {fmt!r} 既不是 ascii 也不是 binary</translation></message><message><source>PLY file does not start with a vertex element</source><translation>PLY 文件的第一个元素不是 vertex</translation></message><message><source>PLY vertex element has list or no properties</source><translation>PLY 的 vertex 元素含有列表属性或没有属性</translation></message><message><source>PLY vertex count is negative</source><translation>PLY 的顶点数为负数；文件已损坏</translation></message><message><source>truncated PLY: header says {count} vertices, file holds {available}</source><translation>PLY 文件不完整：文件头写明 {count} 个顶点，文件中只有 {available} 个；请重新导出</translation></message><message><source>PLY vertex lines do not hold one value per property</source><translation>PLY 顶点行的数值个数与属性个数不符；文件已损坏</translation></message><message><source>not a LAS file (no LASF header)</source><translation>不是 LAS 文件（没有 LASF 文件头）</translation></message><message><source>truncated LAS: header announces {vlrs} variable-length records and points from byte {offset}, the file has {size} bytes</source><translation>LAS 文件不完整：文件头写明 {vlrs} 条可变长度记录、点数据从第 {offset} 字节开始，而文件只有 {size} 字节；请重新导出</translation></message><message><source>truncated PCD header (no DATA line)</source><translation>PCD 文件头不完整（没有 DATA 行）；文件可能没有写完，请重新扫描</translation></message><message><source>PCD header has no {keyword} line</source><translation>PCD 文件头缺少 {keyword} 行</translation></message><message><source>PCD header FIELDS, SIZE, TYPE and COUNT differ in length</source><translation>PCD 文件头中 FIELDS、SIZE、TYPE 和 COUNT 的项数不一致</translation></message><message><source>PCD header has a non-integer SIZE, COUNT, WIDTH, HEIGHT or POINTS</source><translation>PCD 文件头中 SIZE、COUNT、WIDTH、HEIGHT 或 POINTS 不是整数</translation></message><message><source>PCD header has a negative POINTS or a COUNT below 1</source><translation>PCD 文件头中 POINTS 为负数或 COUNT 小于 1</translation></message><message><source>PCD field {field!r} has unsupported TYPE {pcd_type} SIZE {size}</source><translation>PCD 字段 {field!r} 的类型不受支持（TYPE {pcd_type} SIZE {size}）</translation></message><message><source>PCD DATA {data!r} is not ascii, binary or binary_compressed</source><translation>PCD 的 DATA {data!r} 不是 ascii、binary 或 binary_compressed</translation></message><message><source>PCD header runs past {mib} MiB with no DATA line</source><translation>PCD 文件头超过 {mib} MiB 仍没有 DATA 行；这不是扫描文件</translation></message><message><source>PCD header says {count} points, but the file holds {holds}: the header's POINTS or WIDTH/HEIGHT is wrong</source><translation>PCD 文件头写明 {count} 个点，但文件中有 {holds} 个：文件头的 POINTS 或 WIDTH/HEIGHT 有误</translation></message><message><source>truncated PCD: binary_compressed data has no size words</source><translation>PCD 文件不完整：binary_compressed 数据缺少长度字；请重新扫描</translation></message><message><source>PCD binary_compressed size {size} does not match {count} points of {itemsize} bytes</source><translation>PCD 的 binary_compressed 长度 {size} 与 {count} 个点（每点 {itemsize} 字节）不符</translation></message><message><source>truncated PCD: compressed data is shorter than its size word says</source><translation>PCD 文件不完整：压缩数据比长度字所写的短；请重新扫描</translation></message><message><source>PCD binary_compressed data does not decompress to the stated size</source><translation>PCD 的 binary_compressed 数据解压后的长度与所写不符；文件已损坏</translation></message><message><source>Too few points on the {panel} panel ({inliers}, need {need}) to trust its line.</source><translation>{panel}板上的点太少（{inliers} 个，至少需要 {need} 个），无法可靠拟合其直线。</translation></message><message><source>The {panel} panel is not one straight face: only {percent:.0f}% of its points fit a line.</source><translation>{panel}板不是一个平直的面：只有 {percent:.0f}% 的点落在一条直线上。</translation></message><message><source>The {panel} panel is not straight enough (line RMS {rms_cm:.1f} cm, limit {limit_cm:.1f} cm).</source><translation>{panel}板不够平直（直线均方根 {rms_cm:.1f} cm，上限 {limit_cm:.1f} cm）。</translation></message><message><source>The {panel} panel runs to the edge of the parking rectangle; its far end is not seen.</source><translation>{panel}板一直延伸到停车区域边缘，看不到它的远端。</translation></message><message><source>Only {percent:.0f}% of the {panel} panel is visible; something hides it.</source><translation>{panel}板只有 {percent:.0f}% 可见，有物体遮挡。</translation></message><message><source>The {panel} panel bulges by {bulge_cm:.0f} cm; the truck is deformed.</source><translation>{panel}板鼓出 {bulge_cm:.0f} cm，车厢已变形。</translation></message><message><source>The side and rear panels meet at {angle:.1f} deg, not at a right angle; the panels were not found reliably.</source><translation>侧板与后板的夹角为 {angle:.1f} 度，不是直角；未能可靠找到车厢板。</translation></message><message><source>The measured compartment length {length:.2f} m is outside {lo:g}..{hi:g} m.</source><translation>测得的车厢长度 {length:.2f} m 超出 {lo:g}..{hi:g} m 范围。</translation></message><message><source>The measured compartment width {width:.2f} m is outside {lo:g}..{hi:g} m.</source><translation>测得的车厢宽度 {width:.2f} m 超出 {lo:g}..{hi:g} m 范围。</translation></message><message><source>The compartment reaches outside the parking rectangle; the truck is not parked in it.</source><translation>车厢超出了停车区域，车辆没有停在区域内。</translation></message><message><source>The {panel} panel goes on past the end found {end:.2f} m from the rear corner ({percent:.0f}% of its points continue there); its end is not certain.</source><translation>{panel}板在距后角 {end:.2f} m 处找到的端点之后仍在延续（{percent:.0f}% 的点继续延伸），其端点不确定。</translation></message><message><source>The side panel's end found by the walk ({walk:.2f} m from the rear) and the front panel's inner face ({face:.2f} m with the panel thickness) disagree by {apart_cm:.0f} cm (tolerance {tol_cm:.0f} cm); the compartment's end is not certain.</source><translation>沿侧板找到的端点（距后部 {walk:.2f} m）与前板内侧面（计入板厚为 {face:.2f} m）相差 {apart_cm:.0f} cm（容差 {tol_cm:.0f} cm），车厢端点不确定。</translation></message><message><source>The side panel's top edge changes by {step_cm:.0f} cm {at:.2f} m from the rear and stays so up to the end found {before:.2f} m on: the side may run on into a cab or a load close in front; the compartment's end is not certain.</source><translation>侧板顶边在距后部 {at:.2f} m 处变化了 {step_cm:.0f} cm，并一直保持到 {before:.2f} m 之后找到的端点：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。</translation></message><message><source>A wall at panel height crosses the compartment {at:.2f} m from the rear, {before:.2f} m before the end found: the side panel may run on into a cab or a load close in front; the compartment's end is not certain.</source><translation>在距后部 {at:.2f} m 处（找到的端点之前 {before:.2f} m）有一道与车厢板同高的墙横穿车厢：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。</translation></message><message><source>A wall facing the scanner crosses the compartment {at:.2f} m from the rear, {before:.2f} m before the end found: the side panel may run on into a cab or a load close in front; the compartment's end is not certain.</source><translation>在距后部 {at:.2f} m 处（找到的端点之前 {before:.2f} m）有一道面向扫描仪的墙横穿车厢：侧板可能延伸到驾驶室或紧挨在前的货物，车厢端点不确定。</translation></message><message><source>Rays from the scanner passed through the {wall} panel found, {at:.2f} m from its corner ({percent:.0f}% of the rays that reached it there, limit {limit:.0f}%): no panel stands there; the compartment is not where it was found.</source><translation>扫描仪的光线在距角点 {at:.2f} m 处穿过了找到的{wall}板（到达该处的光线中 {percent:.0f}% 穿过，上限 {limit:.0f}%）：那里没有车厢板，车厢不在找到的位置。</translation></message><message><source>The rear panel should be seen from inside (rear far) but the scanner stands behind it; the layout does not match this truck.</source><translation>后板应从车厢内侧看到（后部在远端），但扫描仪位于其后方；布局设置与此车不符。</translation></message><message><source>The side panel runs on {step_cm:.1f} cm behind the rear panel's line, more than its thickness ({rim_cm:.1f} cm at its top rim); the rear corners are not certain.</source><translation>侧板越过后板直线 {step_cm:.1f} cm，超过板厚（顶沿处 {rim_cm:.1f} cm），后角不确定。</translation></message><message><source>The rear panel is seen only from inside and its thickness could not be measured (one of its two estimates found no points); the rear corners are not certain.</source><translation>后板只能从内侧看到，无法测量其厚度（两种估计之一没有找到点），后角不确定。</translation></message><message><source>The rear panel is seen only from inside and its thickness could not be measured consistently ({rough_cm:.1f} cm against {edge_cm:.1f} cm, tolerance {tol_cm:.0f} cm).</source><translation>后板只能从内侧看到，其厚度测量结果不一致（{rough_cm:.1f} cm 与 {edge_cm:.1f} cm，容差 {tol_cm:.0f} cm）。</translation></message><message><source>The scan is too sparse to judge: {found:.1f} returns per square degree over the parking rectangle, the method is validated from {need:.0f}; check the scan's duration and the scanner's settings.</source><translation>扫描点太稀疏，无法判断：停车区域内每平方度只有 {found:.1f} 个回波，本方法在 {need:.0f} 个及以上才经过验证；请检查扫描时长和扫描仪设置。</translation></message><message><source>The measured panel thickness {thickness_cm:.1f} cm is outside {lo_cm:.0f}..{hi_cm:.0f} cm; the rear corners are not certain.</source><translation>测得的板厚 {thickness_cm:.1f} cm 超出 {lo_cm:.0f}..{hi_cm:.0f} cm 范围，后角不确定。</translation></message><message><source>The compartment ({length:.2f} x {width:.2f} m) is too small for a sampling margin of {margin} m.</source><translation>车厢（{length:.2f} x {width:.2f} m）太小，无法留出 {margin} m 的扦样边距。</translation></message><message><source>Someone may be on the load: a person-sized shape stands {height:.1f} m above the grain inside the compartment; nothing is sampled until it is clear.</source><translation>货物上可能有人：车厢内有一个人形物体高出粮面 {height:.1f} m；在其离开之前不进行扦样。</translation></message><message><source>The floor's height is not known: the scanned side panel's lower edge was not seen; set [sampling] floor_height in the site file.</source><translation>车厢底板高度未知：没有看到所扫描侧板的下沿；请在场地文件中设置 [sampling] floor_height。</translation></message><message><source>Sampling point {point} ({pattern}) cannot be placed {clearance:.2f} m clear of what stands above the grain anywhere in its cell; the plan is refused.</source><translation>扦样点 {point}（{pattern}）在其单元内的任何位置都无法与粮面上方的物体保持 {clearance:.2f} m 的距离；作业计划被拒绝。</translation></message><message><source>The grain surface under sampling point {point} ({pattern}) was not seen anywhere in its cell; the plan is refused.</source><translation>在扦样点 {point}（{pattern}）的单元内任何位置都没有看到粮面；作业计划被拒绝。</translation></message><message><source>The grain around sampling point {point} ({pattern}) was not seen {clearance:.2f} m all round anywhere in its cell (a shadow may hide something standing there); the plan is refused.</source><translation>在扦样点 {point}（{pattern}）的单元内任何位置，其周围 {clearance:.2f} m 范围内的粮面都没有被完整看到（阴影中可能有物体）；作业计划被拒绝。</translation></message><message><source>The grain at sampling point {point} ({pattern}) was seen only on patches smaller than {area:.1f} square metres with unseen ground all round them anywhere in its cell: such a patch may be the top of something lying on the load; the plan is refused.</source><translation>在扦样点 {point}（{pattern}）的单元内，粮面只在面积小于 {area:.1f} 平方米、四周都没有被看到的小块区域上被看到：这样的小块可能是压在粮上的物体的顶面；作业计划被拒绝。</translation></message><message><source>The compartment looks empty: no grain deeper than {depth:.2f} m above the floor's clearance was seen; nothing to sample.</source><translation>车厢看起来是空的：没有看到底板安全距离以上超过 {depth:.2f} m 的粮层；无需扦样。</translation></message><message><source>There is no grain deeper than {depth:.2f} m above the floor's clearance under sampling point {point} ({pattern}) anywhere in its cell; the plan is refused.</source><translation>在扦样点 {point}（{pattern}）的单元内任何位置，底板安全距离以上的粮层都不超过 {depth:.2f} m；作业计划被拒绝。</translation></message><message><source>No side panel was found in the parking rectangle.</source><translation>在停车区域内没有找到侧板。</translation></message><message><source>No rear panel was found in the parking rectangle.</source><translation>在停车区域内没有找到后板。</translation></message><message><source>The side and rear panel lines are parallel; the panels were not found.</source><translation>侧板与后板的直线平行，未能找到车厢板。</translation></message><message><source>arm controller does not take the DEPTH block (registers 300..303 answer 'illegal data address'): depth limits are not sent; the controller's own depth logic applies</source><translation>机械臂控制器不接收 DEPTH 块（寄存器 300..303 应答“非法数据地址”）：不发送深度限值；由控制器自身的深度逻辑控制</translation></message><message><source>arm controller does not take the DEPTH block (registers 300..303 answer 'illegal data address') and [arm] depth_block is "required": nothing was sent; load the controller program with the DEPTH block (docs/contract.md) or set depth_block = "auto"</source><translation>机械臂控制器不接收 DEPTH 块（寄存器 300..303 应答“非法数据地址”），而 [arm] depth_block 为 "required"：未发送任何内容；请为控制器装入含 DEPTH 块的程序（docs/contract.md），或设置 depth_block = "auto"</translation></message><message><source>depth limits are not sent ([arm] depth_block = "off"); the controller's own depth logic applies</source><translation>不发送深度限值（[arm] depth_block = "off"）；由控制器自身的深度逻辑控制</translation></message><message><source>arm controller speaks protocol {got}, truckloc needs {need}</source><translation>机械臂控制器使用协议 {got}，truckloc 需要协议 {need}</translation></message><message><source>arm controller is not ready (state {state}, fault {fault}, done {done}, ack plan {ack}, plan {plan} ({count} points)); nothing was sent</source><translation>机械臂控制器未就绪（状态 {state}，故障 {fault}，已完成 {done}，已确认计划 {ack}，计划 {plan}（{count} 个点））；未发送任何内容</translation></message><message><source>arm controller is not ready (state {state}, fault {fault}, done {done}, ack plan {ack}, plan {plan} ({count} points)); it was not started</source><translation>机械臂控制器未就绪（状态 {state}，故障 {fault}，已完成 {done}，已确认计划 {ack}，计划 {plan}（{count} 个点））；计划未启动</translation></message><message><source>lost the arm link before the plan was started, for {lost:.1f} s ({err}); nothing was written</source><translation>计划启动前与机械臂的连接中断了 {lost:.1f} 秒（{err}）；未写入任何内容</translation></message><message><source>lost the arm link before the plan was started, for {lost:.1f} s ({err}); the plan's points may have been written in part, but it was not started</source><translation>计划启动前与机械臂的连接中断了 {lost:.1f} 秒（{err}）；计划的点可能已部分写入，但计划未启动</translation></message><message><source>arm controller does not hold the plan as written after {attempts} attempts; plan {plan} was not started</source><translation>尝试 {attempts} 次后，机械臂控制器中保存的计划仍与写入的不一致；计划 {plan} 未启动</translation></message><message><source>arm controller refused plan {plan} (state {state}, fault {fault}); it was not started</source><translation>机械臂控制器拒绝了计划 {plan}（状态 {state}，故障 {fault}）；计划未启动</translation></message><message><source>arm controller lost plan {plan} before starting it (restarted?); it was not started, send it again</source><translation>机械臂控制器在启动计划 {plan} 之前丢失了它（是否重启过？）；计划未启动，请重新发送</translation></message><message><source>arm controller did not take plan {plan}; it was not started</source><translation>机械臂控制器没有接受计划 {plan}；计划未启动</translation></message><message><source>no answer from the arm controller after the start of plan {plan} for {wait:g} s: it may have started; check the machine before sending again</source><translation>发出计划 {plan} 的启动命令后，机械臂控制器 {wait:g} 秒内没有应答：计划可能已启动；重新发送前请检查机器</translation></message><message><source>arm controller took plan {plan} but did not clear COMMAND within {wait:g} s; check the machine</source><translation>机械臂控制器已接受计划 {plan}，但 {wait:g} 秒内没有清除 COMMAND；请检查机器</translation></message><message><source>arm controller did not take plan {plan} within {wait:g} s; the start request was withdrawn (abort sent)</source><translation>机械臂控制器 {wait:g} 秒内没有接受计划 {plan}；启动请求已撤回（已发送中止）</translation></message><message><source>arm controller did not take plan {plan} within {wait:g} s; the start request could not be withdrawn: check the machine</source><translation>机械臂控制器 {wait:g} 秒内没有接受计划 {plan}；无法撤回启动请求：请检查机器</translation></message><message><source>lost the arm link during plan {plan} after {done} of {count} points ({err}); the machine may still be running it: check it before sending again</source><translation>执行计划 {plan} 时与机械臂的连接中断，已完成 {done} / {count} 个点（{err}）；机器可能仍在执行：重新发送前请检查</translation></message><message><source>arm controller no longer holds plan {plan} (acknowledged {ack}, state {state}) after {done} of {count} points: it restarted; the plan was not restarted</source><translation>机械臂控制器已不再保存计划 {plan}（已确认 {ack}，状态 {state}），此时已完成 {done} / {count} 个点：控制器已重启；计划没有重新启动</translation></message><message><source>arm controller reports {done_now} points done after {done} of {count}</source><translation>机械臂控制器报告已完成 {done_now} 个点，而此前为 {done} / {count}</translation></message><message><source>plan {plan} did not finish within {timeout:g} s ({done} of {count} points)</source><translation>计划 {plan} 未在 {timeout:g} 秒内完成（已完成 {done} / {count} 个点）</translation></message><message><source>motor speed {rpm} rpm does not fit the drive's speed register (speed_scale {scale})</source><translation>电机转速 {rpm} rpm 超出驱动器转速寄存器的范围（speed_scale {scale}）</translation></message><message><source>motor drive reports a fault; check the drive and its display</source><translation>电机驱动器报告故障；请检查驱动器及其显示屏</translation></message><message><source>motor did not reach {rpm:g} rpm within {timeout:g} s (measured {measured:.3f} rpm)</source><translation>电机未能在 {timeout:g} 秒内达到 {rpm:g} rpm（实测 {measured:.3f} rpm）</translation></message><message><source>motor encoder could not be read: {err}</source><translation>无法读取电机编码器：{err}</translation></message><message><source>motor encoder readings stopped arriving</source><translation>电机编码器读数中断</translation></message><message><source>the motor encoder gave fewer than two readings</source><translation>电机编码器的读数少于两个</translation></message><message><source>motor encoder jumped {deg:+.1f} degrees in {dt:.2f} s</source><translation>电机编码器在 {dt:.2f} 秒内跳变 {deg:+.1f} 度</translation></message><message><source>motor encoder stalled (moved {moved:.0f} counts in {seconds:g} s)</source><translation>电机编码器停滞（{seconds:g} 秒内只移动了 {moved:.0f} 个计数）</translation></message><message><source>motor not at speed: {rpm:.3f} rpm measured, {expected:g} rpm set</source><translation>电机转速不对：实测 {rpm:.3f} rpm，设定 {expected:g} rpm</translation></message><message><source>scan stopped: {problems}</source><translation>扫描已停止：{problems}</translation></message><message><source>no LiDAR packet on UDP port {port} for {timeout:g} s: check the sensor's power, cable and that it sends to this computer's address</source><translation>UDP 端口 {port} 上 {timeout:g} 秒内没有收到激光雷达数据包：请检查传感器的电源、电缆，并确认它发送到本机地址</translation></message><message><source>pcap file {path} does not exist</source><translation>录制文件（pcap）{path} 不存在；请检查站点文件 [lidar] pcap 的路径</translation></message><message><source>{path} is not a readable pcap file: {detail}</source><translation>{path} 不是可读取的 pcap 文件；请换一个录制文件（读取信息：{detail}）</translation></message><message><source>pcap file {path} holds no Velodyne data packets</source><translation>pcap 文件 {path} 中没有 Velodyne 数据包；请确认录制的是激光雷达的数据</translation></message><message><source>cannot read {path}: {detail}</source><translation>无法读取 {path}，请检查文件权限。系统信息：{detail}</translation></message><message><source>{path} is not a pcap file (too short)</source><translation>{path} 不是 pcap 文件（文件太短）</translation></message><message><source>{path} is not a little-endian Ethernet pcap file</source><translation>{path} 不是小端字节序的以太网 pcap 文件</translation></message><message><source>{path} ends inside a packet (cut short while written?)</source><translation>{path} 在一个数据包中间结束（是否在写入时被中断？）；请重新录制</translation></message><message><source>station file {path}, line {line}: {where}: {detail}</source><translation>站点文件 {path}，第 {line} 行：{where}：{detail}</translation></message><message><source>station file {path}: {where}: {detail}</source><translation>站点文件 {path}：{where}：{detail}</translation></message><message><source>station file {path}, line {line}: {detail}</source><translation>站点文件 {path}，第 {line} 行：{detail}</translation></message><message><source>station file {path}: {detail}</source><translation>站点文件 {path}：{detail}</translation></message><message><source>station file {path} does not exist</source><translation>站点文件 {path} 不存在；请检查路径，或在技术员模式 → 设置中选择站点文件</translation></message><message><source>station file {path} cannot be read: {detail}</source><translation>无法读取站点文件 {path}，请检查文件权限，并确认它是 UTF-8 文本。系统信息：{detail}</translation></message><message><source>station file {path} is not valid TOML: {detail}</source><translation>站点文件 {path} 不是有效的 TOML 文件，请检查写法（解析器信息：{detail}）</translation></message><message><source>station file {path}: schema_version {version!r} is not supported (this truckloc reads {supported})</source><translation>站点文件 {path}：不支持 schema_version {version!r}（本 truckloc 读取版本 {supported}）；请升级 truckloc 或改用对应版本的站点文件</translation></message><message><source>must be a table</source><translation>必须是一个表</translation></message><message><source>must be true or false</source><translation>必须是 true 或 false</translation></message><message><source>must be a whole number, got {value!r}</source><translation>必须是整数，实际为 {value!r}</translation></message><message><source>must be positive, got {value}</source><translation>必须是正数，实际为 {value}</translation></message><message><source>must be {low}..{high}, got {value}</source><translation>必须在 {low}..{high} 之间，实际为 {value}</translation></message><message><source>must be a number, got {value!r}</source><translation>必须是数字，实际为 {value!r}</translation></message><message><source>must be finite</source><translation>必须是有限的数字</translation></message><message><source>must be a string, got {value!r}</source><translation>必须是带引号的文本，实际为 {value!r}</translation></message><message><source>must be a list</source><translation>必须是列表</translation></message><message><source>must be three numbers [x, y, z] in metres</source><translation>必须是三个数字 [x, y, z]，单位为米</translation></message><message><source>must be a list of strings</source><translation>必须是文本的列表</translation></message><message><source>unsupported value</source><translation>不支持的值</translation></message><message><source>unknown key; did you mean {close!r}? (known: {known})</source><translation>未知的键；是否应为 {close!r}？（可用的键：{known}）</translation></message><message><source>unknown key; did you mean {close!r} or {other!r}? (known: {known})</source><translation>未知的键；是否应为 {close!r} 或 {other!r}？（可用的键：{known}）</translation></message><message><source>unknown table or key {name!r} (known: {known})</source><translation>未知的表或键 {name!r}（可用的：{known}）</translation></message><message><source>unknown table or key {name!r}; did you mean {close!r}? (known: {known})</source><translation>未知的表或键 {name!r}；是否应为 {close!r}？（可用的：{known}）</translation></message><message><source>unknown table or key {name!r}; did you mean {close!r} or {other!r}? (known: {known})</source><translation>未知的表或键 {name!r}；是否应为 {close!r} 或 {other!r}？（可用的：{known}）</translation></message><message><source>unknown truck {name!r} (choose one of: {known})</source><translation>未知的车型 {name!r}（可选：{known}）</translation></message><message><source>unknown truck {name!r}; did you mean {close!r}? (choose one of: {known})</source><translation>未知的车型 {name!r}；是否应为 {close!r}？（可选：{known}）</translation></message><message><source>unknown truck {name!r}; did you mean {close!r} or {other!r}? (choose one of: {known})</source><translation>未知的车型 {name!r}；是否应为 {close!r} 或 {other!r}？（可选：{known}）</translation></message><message><source>unknown hard case {name!r} (choose from: {known})</source><translation>未知的困难情形 {name!r}（可选：{known}）</translation></message><message><source>unknown hard case {name!r}; did you mean {close!r}? (choose from: {known})</source><translation>未知的困难情形 {name!r}；是否应为 {close!r}？（可选：{known}）</translation></message><message><source>unknown hard case {name!r}; did you mean {close!r} or {other!r}? (choose from: {known})</source><translation>未知的困难情形 {name!r}；是否应为 {close!r} 或 {other!r}？（可选：{known}）</translation></message></context><context><name>Figures</name><message><source>side</source><translation>侧</translation></message><message><source>rear</source><translation>后</translation></message><message><source>front</source><translation>前</translation></message><message><source>arm controller</source><translation>机械臂控制器</translation></message><message><source>motor drive</source><translation>电机驱动器</translation></message><message><source>simulated arm</source><translation>模拟机械臂</translation></message><message><source>random</source><translation>随机</translation></message><message><source>stratified</source><translation>分层随机</translation></message><message><source>five-point</source><translation>五点法</translation></message><message><source>grid</source><translation>网格</translation></message><message><source>custom</source><translation>自定义</translation></message><message><source>; </source><translation>；</translation></message><message><source>float</source><translation>小数</translation></message><message><source>int</source><translation>整数</translation></message><message><source>str</source><translation>文本</translation></message><message><source>bool</source><translation>真假值</translation></message><message><source>list</source><translation>列表</translation></message><message><source>dict</source><translation>表</translation></message><message><source>datetime</source><translation>日期时间</translation></message><message><source>date</source><translation>日期</translation></message><message><source>time</source><translation>时间</translation></message><message><source>left</source><translation>左</translation></message><message><source>right</source><translation>右</translation></message><message><source>ready</source><translation>就绪</translation></message><message><source>moving</source><translation>移动中</translation></message><message><source>sampling</source><translation>扦样中</translation></message><message><source>done</source><translation>完成</translation></message><message><source>aborted</source><translation>已中止</translation></message><message><source>fault</source><translation>故障</translation></message></context></TS>