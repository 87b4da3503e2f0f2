<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>HistoryWidget</name>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="175" />
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="176" />
        <source>To</source>
        <translation>到</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="185" />
        <source>any outcome</source>
        <translation>任意结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="189" />
        <source>truck id</source>
        <translation>车牌号/票号</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="192" />
        <source>Filter</source>
        <translation>筛选</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="193" />
        <source>Export selected to CSV…</source>
        <translation>导出所选为 CSV…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="194" />
        <source>Open run</source>
        <translation>打开作业</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="215" />
        <source>Length</source>
        <translation>长度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="219" />
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/history_table.py" line="284" />
        <source>%n run(s)</source>
        <translation><numerusform>%n 次作业</numerusform></translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="294" />
        <source>Select the runs to export first.</source>
        <translation>请先选择要导出的作业。</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/history_table.py" line="301" />
        <source>%n run(s) exported to </source>
        <translation><numerusform>已导出 %n 次作业到 </numerusform></translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="306" />
        <source>Export runs</source>
        <translation>导出作业</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/history_table.py" line="306" />
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
<message><source>sent</source><translation>已发送</translation></message><message><source>refused</source><translation>已拒绝</translation></message><message><source>aborted</source><translation>已中止</translation></message><message><source>failed</source><translation>未定位</translation></message></context>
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
        <source>failed</source>
        <translation>未定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="118" />
        <source>Select a run in the history first.</source>
        <translation>请先在历史记录中选择一次作业。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="121" />
        <source>Save the run's report</source>
        <translation>保存作业报告</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="151" />
        <source>Report saved to %s</source>
        <translation>报告已保存到 %s</translation>
    </message>
</context>
<context>
    <name>RecordsUi</name>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="83" />
        <location filename="../../truckloc_gui/records_view/ui.py" line="140" />
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="106" />
        <source>Report (PDF)...</source>
        <translation>报告 (PDF)…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="107" />
        <source>Verify with this run...</source>
        <translation>用此记录校验…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="124" />
        <source>Verification</source>
        <translation>校验</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="142" />
        <source>Report of the selected run (PDF)...</source>
        <translation>所选记录的报告 (PDF)…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="144" />
        <location filename="../../truckloc_gui/records_view/ui.py" line="166" />
        <source>Verify against a reference truck...</source>
        <translation>用参考车辆校验…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="147" />
        <source>Operator name...</source>
        <translation>操作员姓名…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="149" />
        <source>&amp;Records</source>
        <translation>记录(&amp;R)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="165" />
        <source>Sign in for the audit trail...</source>
        <translation>登录（用于审计记录）…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="169" />
        <source>Site saves and verifications are recorded with the signed-in technician's name. Leaving technician mode signs out.</source>
        <translation>保存场地文件和校验时会记录已登录技术员的姓名。退出技术员模式即注销。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="177" />
        <source>Records</source>
        <translation>记录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="222" />
        <source>History unavailable: %s</source>
        <translation>历史记录不可用：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="281" />
        <source>Run %d recorded in the history.</source>
        <translation>第 %d 次作业已记入历史。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="300" />
        <source>Signed in: %s</source>
        <translation>已登录：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="302" />
        <source>Not signed in: saving the site asks for your name and PIN.</source>
        <translation>未登录：保存场地文件时会要求输入姓名和 PIN。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="313" />
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/ui.py" line="314" />
        <source>Name recorded with each run:</source>
        <translation>每次作业记录的姓名：</translation>
    </message>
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
        <source>failed</source>
        <translation>未定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="118" />
        <source>Select a run in the history first.</source>
        <translation>请先在历史记录中选择一次作业。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="121" />
        <source>Save the run's report</source>
        <translation>保存作业报告</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/past_runs.py" line="151" />
        <source>Report saved to %s</source>
        <translation>报告已保存到 %s</translation>
    </message>
<message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="42" />
        <source>Sign in as a technician first (Records tab of technician mode).</source>
        <translation>请先以技术员身份登录（技术员模式的“记录”页）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="64" />
        <source>The site was not saved: no history to audit it.</source>
        <translation>场地文件未保存：没有可写入审计记录的历史库。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="70" />
        <source>Site not saved: a technician must sign in with a name and PIN.</source>
        <translation>场地文件未保存：技术员须用姓名和 PIN 登录。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="82" />
        <source>Site saved to %s by %s; %d change(s) audited (previous kept as .bak)</source>
        <translation>场地文件已保存到 %s（技术员 %s）；已审计 %d 项更改（旧文件保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="117" />
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="117" />
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="119" />
        <source>Verification recorded: %s, deviation %.1f cm.</source>
        <translation>校验已记录：%s，偏差 %.1f cm。</translation>
    </message>
</context>
<context>
    <name>TechnicianRecords</name>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="42" />
        <source>Sign in as a technician first (Records tab of technician mode).</source>
        <translation>请先以技术员身份登录（技术员模式的“记录”页）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="64" />
        <source>The site was not saved: no history to audit it.</source>
        <translation>场地文件未保存：没有可写入审计记录的历史库。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="70" />
        <source>Site not saved: a technician must sign in with a name and PIN.</source>
        <translation>场地文件未保存：技术员须用姓名和 PIN 登录。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="82" />
        <source>Site saved to %s by %s; %d change(s) audited (previous kept as .bak)</source>
        <translation>场地文件已保存到 %s（技术员 %s）；已审计 %d 项更改（旧文件保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="117" />
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="117" />
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/records_view/technician.py" line="119" />
        <source>Verification recorded: %s, deviation %.1f cm.</source>
        <translation>校验已记录：%s，偏差 %.1f cm。</translation>
    </message>
</context>
<context>
    <name>TechnicianSignInDialog</name>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="32" />
        <source>Technician sign-in</source>
        <translation>技术员登录</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="42" />
        <source>No technician yet: create the first one.</source>
        <translation>尚无技术员：请创建第一位。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="43" />
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="44" />
        <source>PIN</source>
        <translation>PIN</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="46" />
        <source>PIN again</source>
        <translation>再次输入 PIN</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/signin.py" line="62" />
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
    <name>WindowVerificationDialog</name>
    <message>
        <location filename="../../truckloc_gui/records_view/verify.py" line="30" />
        <source>from the truck located in the window</source>
        <translation>取自窗口中刚定位的车辆</translation>
    </message>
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
<context><name>HistoryModel</name><message><source>Run</source><translation>作业</translation></message><message><source>Time (UTC)</source><translation>时间 (UTC)</translation></message><message><source>Station</source><translation>站点</translation></message><message><source>Operator</source><translation>操作员</translation></message><message><source>Truck id</source><translation>车牌号/票号</translation></message><message><source>Decision</source><translation>决定</translation></message><message><source>Length (m)</source><translation>长度 (m)</translation></message><message><source>Width (m)</source><translation>宽度 (m)</translation></message><message><source>Seed</source><translation>随机种子</translation></message><message><source>Scan</source><translation>扫描</translation></message></context></TS>